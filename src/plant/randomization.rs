//! Parameter error: a plant whose true parameters differ from its model's by factors, fixed or
//! drawn at every reset (domain randomization, as mjlab's "reset" mode). The draws come from
//! the episode's own stream ([`StreamId::Parameters`]), so randomizing a parameter leaves every
//! other noise stream unchanged, and a draw from `[f, f]` is `f` exactly.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::plant::noise::{GaussianStream, StreamId};

/// A factor on a nominal parameter: one value, or a range drawn uniformly at every reset.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum Factor {
    /// The same factor in every episode.
    Fixed(f64),
    /// `[low, high]`: a factor drawn uniformly from it at every reset.
    #[schema(value_type = FactorRange)]
    Drawn([f64; 2]),
}

/// The document's schema of a range: two numbers.
pub struct FactorRange;

impl utoipa::PartialSchema for FactorRange {
    fn schema() -> utoipa::openapi::RefOr<utoipa::openapi::schema::Schema> {
        use utoipa::openapi::schema::{ArrayBuilder, ObjectBuilder, Type};
        ArrayBuilder::new()
            .items(ObjectBuilder::new().schema_type(Type::Number))
            .min_items(Some(2))
            .max_items(Some(2))
            .description(Some("[low, high], low <= high"))
            .into()
    }
}

impl utoipa::ToSchema for FactorRange {}

impl Default for Factor {
    fn default() -> Self {
        Self::Fixed(1.0)
    }
}

impl Factor {
    /// Whether every draw is 1 (the plant is its model in this parameter).
    pub fn is_nominal(&self) -> bool {
        match *self {
            Self::Fixed(f) => f == 1.0,
            Self::Drawn([low, high]) => low == 1.0 && high == 1.0,
        }
    }

    /// Checks the factor: finite, positive, and a range with `low <= high`; `key` names it.
    pub fn validate(&self, key: &str) -> Result<()> {
        let bad = |why: &str| Err(Error::Config(format!("{key}: {why}")));
        let (low, high) = match *self {
            Self::Fixed(f) => (f, f),
            Self::Drawn([low, high]) => (low, high),
        };
        if !(low.is_finite() && high.is_finite()) {
            return bad("must be finite");
        }
        if low <= 0.0 {
            return bad("a factor must be > 0");
        }
        if low > high {
            return bad("a range is [low, high] with low <= high");
        }
        // Bounded so that a scaled parameter stays within the range the plant was checked on.
        if high > 100.0 {
            return bad("a factor must be at most 100");
        }
        Ok(())
    }

    /// This episode's factor: the fixed one, or a draw from `draws`.
    pub fn draw(&self, draws: &mut GaussianStream) -> f64 {
        match *self {
            Self::Fixed(f) => f,
            Self::Drawn([low, high]) => draws.uniform(low, high),
        }
    }
}

/// The stream an episode's parameters are drawn from, continued across resets without a seed
/// as the noise streams are.
#[derive(Clone, Debug)]
pub struct ParameterDraws(GaussianStream);

impl ParameterDraws {
    /// The draws of the episode seeded with `seed`.
    pub fn new(seed: u64) -> Self {
        Self(GaussianStream::new(seed, StreamId::Parameters))
    }

    /// `N` factors, one draw each, in order.
    pub fn factors<const N: usize>(&mut self, factor: &Factor) -> [f64; N] {
        std::array::from_fn(|_| factor.draw(&mut self.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_are_checked_by_name() {
        for (factor, why) in [
            (Factor::Fixed(f64::NAN), "finite"),
            (Factor::Fixed(0.0), "> 0"),
            (Factor::Drawn([-0.5, 1.0]), "> 0"),
            (Factor::Drawn([1.2, 0.8]), "low <= high"),
            (Factor::Drawn([1.0, f64::INFINITY]), "finite"),
            (Factor::Fixed(1e3), "at most 100"),
        ] {
            let err = factor.validate("gamma_scale").unwrap_err().to_string();
            assert!(err.contains("gamma_scale") && err.contains(why), "{err}");
        }
        assert!(Factor::Drawn([0.8, 1.2]).validate("x").is_ok());
    }

    #[test]
    fn draws_lie_in_their_range_replay_by_seed_and_a_point_range_is_its_point() {
        let range = Factor::Drawn([0.8, 1.2]);
        let a: [f64; 64] = ParameterDraws::new(3).factors(&range);
        let b: [f64; 64] = ParameterDraws::new(3).factors(&range);
        assert_eq!(a, b);
        assert!(a.iter().all(|f| (0.8..1.2).contains(f)));
        let c: [f64; 64] = ParameterDraws::new(4).factors(&range);
        assert_ne!(a, c);
        // A zero-width range is its point, bit for bit, and nominal at 1.
        let point: [f64; 4] = ParameterDraws::new(3).factors(&Factor::Drawn([1.0, 1.0]));
        assert_eq!(point, [1.0; 4]);
        assert!(Factor::Drawn([1.0, 1.0]).is_nominal() && !range.is_nominal());
        // Serde reads a number as a fixed factor and a pair as a range.
        let read: Vec<Factor> = serde_json::from_str("[1.5, [0.5, 2.0]]").unwrap();
        assert_eq!(read, [Factor::Fixed(1.5), Factor::Drawn([0.5, 2.0])]);
    }
}
