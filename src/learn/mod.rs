//! The learning machinery (DESIGN §5, §8): networks on burn's `flex` CPU backend, replay,
//! normalization, advantage estimation, schedules, and the agents built from them. Learning sees
//! plants only through the [`Plant`](crate::plant::Plant) trait.
//!
//! Networks run in f32 (burn's default float); plants, rewards and statistics stay f64.

pub mod agent;
pub mod algorithms;
pub mod checkpoint;
pub mod ddpg;
pub mod gae;
pub mod lyapunov;
pub mod mlp;
pub mod mtlhrl;
pub mod noise;
pub mod normalize;
pub mod off_policy;
pub mod optim;
pub mod policy;
pub mod ppo;
pub mod replay;
pub mod residual;
pub mod run;
pub mod sac;
pub mod schedule;
pub mod soft;
pub mod stability;
pub mod target;

use burn::tensor::{Device, Tensor, TensorData};

use crate::error::{Error, Result};

/// The CPU device the networks live on, without autodiff (acting, targets, evaluation).
pub fn cpu() -> Device {
    Device::flex()
}

/// The training device: the CPU device with autodiff.
pub fn autodiff() -> Device {
    Device::flex().autodiff()
}

/// Seeds the backend's generator (parameter initialization, `Tensor::random`), so runs repeat
/// bit for bit.
pub fn seed_backend(seed: u64) {
    // The autodiff device wraps the same backend: one seed covers both.
    cpu().seed(seed);
}

/// The matrix-multiply kernel burn's CPU backend runs on this machine: gemm picks it at run
/// time (AVX-512 where the CPU has it, else AVX2 with FMA, else scalar code), and the kernels
/// sum in different orders, so a training repeats bit for bit only on machines with the same
/// kernel (necessary, not sufficient: gemm's blocking also follows the caches' sizes).
pub fn matmul_kernel() -> &'static str {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            "x86_64 AVX-512"
        } else if std::arch::is_x86_feature_detected!("fma") {
            "x86_64 AVX2+FMA"
        } else {
            "x86_64 scalar"
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        std::env::consts::ARCH
    }
}

/// A `rows x cols` tensor from row-major f64 values, in the device's float type (f32 unless a
/// process configured f64).
pub fn batch(values: &[f64], rows: usize, cols: usize, device: &Device) -> Tensor<2> {
    debug_assert_eq!(values.len(), rows * cols);
    Tensor::from_data(TensorData::new(values.to_vec(), [rows, cols]), device)
}

/// A tensor's values, row-major, as f64.
pub fn values<const D: usize>(tensor: Tensor<D>) -> Result<Vec<f64>> {
    tensor
        .into_data()
        .convert::<f64>()
        .try_into_vec()
        .map_err(|e| Error::Numerical(format!("reading a tensor: {e:?}")))
}

/// A scalar tensor's value.
pub fn scalar(tensor: Tensor<1>) -> Result<f64> {
    values(tensor)?
        .first()
        .copied()
        .ok_or_else(|| Error::Numerical("an empty tensor where a scalar was expected".into()))
}
