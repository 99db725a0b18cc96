//! Request counts and latencies by route and status, env steps, and live envs, as Prometheus text.

use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::Mutex;
use std::sync::atomic::AtomicU64;

use crate::api::store::lock;

/// Counters of the service.
#[derive(Default)]
pub struct Metrics {
    /// (route, status) -> (requests, total seconds).
    requests: Mutex<BTreeMap<(String, u16), (u64, f64)>>,
    /// Plant steps taken (a vector step of n counts n).
    pub env_steps: AtomicU64,
}

impl Metrics {
    /// Counts one request.
    pub fn record(&self, route: &str, status: u16, seconds: f64) {
        let mut requests = lock(&self.requests);
        let entry = requests
            .entry((route.to_string(), status))
            .or_insert((0, 0.0));
        entry.0 += 1;
        entry.1 += seconds;
    }

    /// The Prometheus text exposition.
    pub fn render(&self, envs: usize, plants: usize) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "# HELP mtlhrl_requests_total Requests by route and status.\n# TYPE mtlhrl_requests_total counter"
        );
        let requests = lock(&self.requests);
        for ((route, status), (count, _)) in requests.iter() {
            let _ = writeln!(
                out,
                "mtlhrl_requests_total{{route=\"{route}\",status=\"{status}\"}} {count}"
            );
        }
        let _ = writeln!(
            out,
            "# HELP mtlhrl_request_seconds Request latency by route.\n# TYPE mtlhrl_request_seconds summary"
        );
        let mut by_route: BTreeMap<&str, (u64, f64)> = BTreeMap::new();
        for ((route, _), (count, seconds)) in requests.iter() {
            let e = by_route.entry(route).or_insert((0, 0.0));
            e.0 += count;
            e.1 += seconds;
        }
        for (route, (count, seconds)) in by_route {
            let _ = writeln!(
                out,
                "mtlhrl_request_seconds_sum{{route=\"{route}\"}} {seconds}"
            );
            let _ = writeln!(
                out,
                "mtlhrl_request_seconds_count{{route=\"{route}\"}} {count}"
            );
        }
        let steps = self.env_steps.load(std::sync::atomic::Ordering::Relaxed);
        let _ = writeln!(
            out,
            "# HELP mtlhrl_env_steps_total Plant steps.\n# TYPE mtlhrl_env_steps_total counter\nmtlhrl_env_steps_total {steps}"
        );
        let _ = writeln!(
            out,
            "# HELP mtlhrl_live_envs Live env sessions.\n# TYPE mtlhrl_live_envs gauge\nmtlhrl_live_envs {envs}"
        );
        let _ = writeln!(
            out,
            "# HELP mtlhrl_live_plants Live plants (a vector env of n counts n).\n# TYPE mtlhrl_live_plants gauge\nmtlhrl_live_plants {plants}"
        );
        out
    }
}
