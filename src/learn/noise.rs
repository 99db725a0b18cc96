//! The agents' seeded noise: one standard-normal stream per use (exploration, replay sampling,
//! V's pretraining states), whose state a checkpoint saves so that a resumed run draws what the
//! uninterrupted one would have.

use burn::tensor::{Device, Tensor, TensorData};
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// A seeded standard-normal stream whose state a checkpoint can save.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseStream {
    rng: Xoshiro256PlusPlus,
}

impl NoiseStream {
    /// A stream from `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
        }
    }

    /// `n` standard normal draws.
    pub fn normals(&mut self, n: usize) -> Vec<f64> {
        (0..n)
            .map(|_| StandardNormal.sample(&mut self.rng))
            .collect()
    }

    /// An `rows x cols` tensor of standard normal draws.
    pub fn tensor(&mut self, rows: usize, cols: usize, device: &Device) -> Tensor<2> {
        let draws: Vec<f32> = (0..rows * cols)
            .map(|_| StandardNormal.sample(&mut self.rng))
            .collect();
        Tensor::from_data(TensorData::new(draws, [rows, cols]), device)
    }

    /// The generator itself (uniform draws, replay sampling).
    pub fn rng(&mut self) -> &mut Xoshiro256PlusPlus {
        &mut self.rng
    }
}
