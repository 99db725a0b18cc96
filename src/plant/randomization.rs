//! Parameter error: a plant whose true parameters differ from its model's, by factors or by
//! values of their own (a payload), fixed or drawn at every reset (domain randomization, as mjlab's "reset" mode). The draws come from
//! the episode's own stream ([`StreamId::Parameters`]), so randomizing a parameter leaves every
//! other noise stream unchanged, and a draw from `[f, f]` is `f` exactly.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::plant::noise::{GaussianStream, StreamId};

/// A parameter of the true plant: one value, or a range drawn uniformly at every reset. A
/// factor on a nominal parameter (`gamma_scale`, `link_mass_scale`) or a value of its own
/// (`payload_mass` in kg); each key states its bounds ([`Parameter::validate_factor`],
/// [`Parameter::validate_within`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(untagged)]
pub enum Parameter {
    /// The same value in every episode.
    Fixed(f64),
    /// `[low, high]`: a value drawn uniformly from it at every reset.
    #[schema(value_type = ParameterRange)]
    Drawn([f64; 2]),
}

/// The document's schema of a range: two numbers.
pub struct ParameterRange;

impl utoipa::PartialSchema for ParameterRange {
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

impl utoipa::ToSchema for ParameterRange {}

impl Default for Parameter {
    fn default() -> Self {
        Self::Fixed(1.0)
    }
}

impl Parameter {
    /// The nominal value of an additive parameter (a payload, a friction, a bias).
    pub const ZERO: Self = Self::Fixed(0.0);

    fn bounds(&self) -> (f64, f64) {
        match *self {
            Self::Fixed(v) => (v, v),
            Self::Drawn([low, high]) => (low, high),
        }
    }

    /// Whether every draw is `value` (the plant is its model in this parameter when `value`
    /// is the nominal one).
    pub fn is_always(&self, value: f64) -> bool {
        self.bounds() == (value, value)
    }

    /// Checks a factor: finite, positive, at most 100, and a range with `low <= high`; `key`
    /// names it.
    pub fn validate_factor(&self, key: &str) -> Result<()> {
        if self.bounds().0 <= 0.0 {
            return Err(Error::Config(format!("{key}: a factor must be > 0")));
        }
        // Bounded so that a scaled parameter stays within the range the plant was checked on.
        self.validate_within(key, 0.0, 100.0)
    }

    /// Checks a value: finite, within `[min, max]`, and a range with `low <= high`; `key`
    /// names it.
    pub fn validate_within(&self, key: &str, min: f64, max: f64) -> Result<()> {
        let bad = |why: String| Err(Error::Config(format!("{key}: {why}")));
        let (low, high) = self.bounds();
        if !(low.is_finite() && high.is_finite()) {
            return bad("must be finite".into());
        }
        if low > high {
            return bad("a range is [low, high] with low <= high".into());
        }
        if low < min || high > max {
            return bad(format!("must lie in [{min}, {max}]"));
        }
        Ok(())
    }

    /// Checks a whole number (a count of control periods): as [`Parameter::validate_within`]
    /// over `[0, max]`, its bounds whole.
    pub fn validate_whole(&self, key: &str, max: f64) -> Result<()> {
        self.validate_within(key, 0.0, max)?;
        let (low, high) = self.bounds();
        if low.fract() != 0.0 || high.fract() != 0.0 {
            return Err(Error::Config(format!("{key}: must be a whole number")));
        }
        Ok(())
    }

    /// This episode's value: the fixed one, or a draw from `draws`.
    pub fn draw(&self, draws: &mut GaussianStream) -> f64 {
        match *self {
            Self::Fixed(v) => v,
            Self::Drawn([low, high]) => draws.uniform(low, high),
        }
    }
}

/// The lines a nominal model's `unmodelled` gives for these parameter-error keys.
pub fn unmodelled_lines(keys: &[String]) -> Vec<String> {
    keys.iter()
        .map(|key| {
            format!(
                "{key}: the plant's differs from this model's (plant.{key}, fixed or drawn at \
                 every reset; an episode's values in info.parameters)"
            )
        })
        .collect()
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

    /// One value.
    pub fn one(&mut self, parameter: &Parameter) -> f64 {
        parameter.draw(&mut self.0)
    }

    /// `N` values, one draw each, in order.
    pub fn values<const N: usize>(&mut self, parameter: &Parameter) -> [f64; N] {
        std::array::from_fn(|_| self.one(parameter))
    }

    /// `n` values, one draw each, in order.
    pub fn each(&mut self, parameter: &Parameter, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.one(parameter)).collect()
    }

    /// A whole number: the fixed one, or uniform over the integers of `[low, high]` (whole
    /// bounds, as [`Parameter::validate_whole`] checks), by one draw as any parameter takes.
    pub fn whole(&mut self, parameter: &Parameter) -> usize {
        let value = match *parameter {
            Parameter::Fixed(v) => v,
            // The floor of a uniform draw from [low, high + 1) is each integer equally often.
            Parameter::Drawn([low, high]) => self.0.uniform(low, high + 1.0).floor().min(high),
        };
        value as usize
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_are_checked_by_name() {
        for (parameter, why) in [
            (Parameter::Fixed(f64::NAN), "finite"),
            (Parameter::Fixed(0.0), "> 0"),
            (Parameter::Drawn([-0.5, 1.0]), "> 0"),
            (Parameter::Drawn([1.2, 0.8]), "low <= high"),
            (Parameter::Drawn([1.0, f64::INFINITY]), "finite"),
            (Parameter::Fixed(1e3), "[0, 100]"),
        ] {
            let err = parameter
                .validate_factor("gamma_scale")
                .unwrap_err()
                .to_string();
            assert!(err.contains("gamma_scale") && err.contains(why), "{err}");
        }
        assert!(Parameter::Drawn([0.8, 1.2]).validate_factor("x").is_ok());
        let mass = |p: Parameter| p.validate_within("payload_mass", 0.0, 100.0);
        assert!(mass(Parameter::Drawn([0.0, 2.0])).is_ok());
        let err = mass(Parameter::Fixed(-1.0)).unwrap_err().to_string();
        assert!(err.contains("payload_mass: must lie in [0, 100]"), "{err}");
        let delay = |p: Parameter| p.validate_whole("torque_delay", 10.0);
        assert!(delay(Parameter::Drawn([0.0, 3.0])).is_ok());
        let err = delay(Parameter::Fixed(1.5)).unwrap_err().to_string();
        assert!(
            err.contains("torque_delay: must be a whole number"),
            "{err}"
        );
    }

    #[test]
    fn draws_lie_in_their_range_replay_by_seed_and_a_point_range_is_its_point() {
        let range = Parameter::Drawn([0.8, 1.2]);
        let a: [f64; 64] = ParameterDraws::new(3).values(&range);
        assert_eq!(a.to_vec(), ParameterDraws::new(3).each(&range, 64));
        assert!(a.iter().all(|f| (0.8..1.2).contains(f)));
        let c: [f64; 64] = ParameterDraws::new(4).values(&range);
        assert_ne!(a, c);
        // A zero-width range is its point, bit for bit, and nominal at 1.
        let point: [f64; 4] = ParameterDraws::new(3).values(&Parameter::Drawn([1.0, 1.0]));
        assert_eq!(point, [1.0; 4]);
        assert!(Parameter::Drawn([1.0, 1.0]).is_always(1.0) && !range.is_always(1.0));
        // Serde reads a number as a fixed value and a pair as a range.
        let read: Vec<Parameter> = serde_json::from_str("[1.5, [0.5, 2.0]]").unwrap();
        assert_eq!(read, [Parameter::Fixed(1.5), Parameter::Drawn([0.5, 2.0])]);
    }

    #[test]
    fn a_whole_number_takes_each_integer_of_its_range_equally_often() {
        let mut draws = ParameterDraws::new(7);
        let mut counts = [0usize; 4];
        for _ in 0..4000 {
            counts[draws.whole(&Parameter::Drawn([0.0, 3.0]))] += 1;
        }
        // Each count is Binomial(4000, 1/4): mean 1000, sd 27; 5 sd either side.
        assert!(counts.iter().all(|c| c.abs_diff(1000) < 137), "{counts:?}");
        assert_eq!(draws.whole(&Parameter::Fixed(2.0)), 2);
        assert_eq!(draws.whole(&Parameter::Drawn([2.0, 2.0])), 2);
    }
}
