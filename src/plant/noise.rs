//! Seeded noise streams (Gaussian, and uniform for random initial states), one per source.
//!
//! Every stream of an episode is derived from the reset seed and the source's fixed stream index
//! by Xoshiro256++ jumps (2^128 draws apart), so streams never overlap and switching one noise
//! source off (scale 0) leaves the draws of every other source unchanged.

use rand::{RngExt, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;

/// Fixed stream indices of the noise sources; a plant uses the ones it has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum StreamId {
    /// Process (Wiener) noise of an SDE, or torque noise of a mechanical plant.
    Process = 0,
    /// Multiplicative actuator noise.
    Actuator = 1,
    /// Sensor noise on the observation.
    Sensor = 2,
    /// A controller's own randomness (exploration, random actions).
    Controller = 3,
    /// Random initial states (plants that draw them at reset).
    InitialState = 4,
    /// The true parameters of a randomized plant, drawn at reset.
    Parameters = 5,
}

/// A stream of independent standard normal draws.
#[derive(Clone, Debug)]
pub struct GaussianStream {
    rng: Xoshiro256PlusPlus,
}

impl GaussianStream {
    /// The stream `id` of the episode seeded with `seed`.
    pub fn new(seed: u64, id: StreamId) -> Self {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        for _ in 0..id as u32 {
            rng.jump();
        }
        Self { rng }
    }

    /// One standard normal draw.
    #[inline]
    pub fn standard_normal(&mut self) -> f64 {
        self.rng.sample(StandardNormal)
    }

    /// One draw uniform in `[low, high)`.
    pub fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.rng.random::<f64>()
    }
}

/// A seed from OS entropy, for a first reset without a seed.
pub fn entropy_seed() -> u64 {
    rand::random()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn streams_of_one_seed_differ_and_replay() {
        let draws = |seed, id| {
            let mut s = GaussianStream::new(seed, id);
            (0..4).map(|_| s.standard_normal()).collect::<Vec<_>>()
        };
        assert_eq!(draws(7, StreamId::Process), draws(7, StreamId::Process));
        assert_ne!(draws(7, StreamId::Process), draws(7, StreamId::Sensor));
        assert_ne!(draws(7, StreamId::Process), draws(8, StreamId::Process));
    }
}
