//! Replay buffers: uniform (a ring of the last `capacity` transitions) and prioritized (sampling
//! proportional to priority^alpha through a sum tree, with importance weights
//! (N P(i))^-beta / max_j (N P(j))^-beta; Schaul et al. 2016).

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

/// Transitions stored column-wise in flat rings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Transitions {
    /// Observation dimension.
    pub obs_dim: usize,
    /// Action dimension.
    pub action_dim: usize,
    /// Capacity in transitions.
    pub capacity: usize,
    /// Slot the next transition goes to.
    next: usize,
    /// Transitions stored (up to `capacity`).
    len: usize,
    observations: Vec<f64>,
    actions: Vec<f64>,
    rewards: Vec<f64>,
    next_observations: Vec<f64>,
    /// 1 where the transition ended in termination (no bootstrap), else 0.
    terminals: Vec<f64>,
}

/// A sampled batch, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// Slots sampled (for priority updates).
    pub indices: Vec<usize>,
    /// `n x obs_dim`.
    pub observations: Vec<f64>,
    /// `n x action_dim`.
    pub actions: Vec<f64>,
    /// `n`.
    pub rewards: Vec<f64>,
    /// `n x obs_dim`.
    pub next_observations: Vec<f64>,
    /// `n`: 1 where terminated.
    pub terminals: Vec<f64>,
    /// `n` importance weights (all 1 for uniform replay).
    pub weights: Vec<f64>,
}

impl Batch {
    /// The critics' regression targets, one a row: r + gamma (1 - terminal) next_value, where
    /// `next_values` holds the (soft) value of each row's next observation. A terminal row
    /// does not bootstrap.
    pub fn td_targets(&self, gamma: f64, next_values: &[f64]) -> Vec<f64> {
        (0..self.rewards.len())
            .map(|k| self.rewards[k] + gamma * (1.0 - self.terminals[k]) * next_values[k])
            .collect()
    }
}

impl Transitions {
    /// An empty ring.
    pub fn new(obs_dim: usize, action_dim: usize, capacity: usize) -> Self {
        Self {
            obs_dim,
            action_dim,
            capacity,
            next: 0,
            len: 0,
            observations: Vec::new(),
            actions: Vec::new(),
            rewards: Vec::new(),
            next_observations: Vec::new(),
            terminals: Vec::new(),
        }
    }

    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether none are stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Stores one transition, overwriting the oldest when full; returns its slot.
    pub fn push(
        &mut self,
        observation: &[f64],
        action: &[f64],
        reward: f64,
        next_observation: &[f64],
        terminated: bool,
    ) -> usize {
        debug_assert_eq!(observation.len(), self.obs_dim);
        debug_assert_eq!(action.len(), self.action_dim);
        let slot = self.next;
        let terminal = if terminated { 1.0 } else { 0.0 };
        if self.len < self.capacity {
            self.observations.extend_from_slice(observation);
            self.actions.extend_from_slice(action);
            self.rewards.push(reward);
            self.next_observations.extend_from_slice(next_observation);
            self.terminals.push(terminal);
            self.len += 1;
        } else {
            let (o, a) = (self.obs_dim, self.action_dim);
            self.observations[slot * o..(slot + 1) * o].copy_from_slice(observation);
            self.actions[slot * a..(slot + 1) * a].copy_from_slice(action);
            self.rewards[slot] = reward;
            self.next_observations[slot * o..(slot + 1) * o].copy_from_slice(next_observation);
            self.terminals[slot] = terminal;
        }
        self.next = (slot + 1) % self.capacity;
        slot
    }

    /// The batch of these slots, with these weights.
    pub fn gather(&self, indices: Vec<usize>, weights: Vec<f64>) -> Batch {
        let (o, a) = (self.obs_dim, self.action_dim);
        let mut batch = Batch {
            observations: Vec::with_capacity(indices.len() * o),
            actions: Vec::with_capacity(indices.len() * a),
            rewards: Vec::with_capacity(indices.len()),
            next_observations: Vec::with_capacity(indices.len() * o),
            terminals: Vec::with_capacity(indices.len()),
            indices: Vec::new(),
            weights,
        };
        for &i in &indices {
            batch
                .observations
                .extend_from_slice(&self.observations[i * o..(i + 1) * o]);
            batch
                .actions
                .extend_from_slice(&self.actions[i * a..(i + 1) * a]);
            batch.rewards.push(self.rewards[i]);
            batch
                .next_observations
                .extend_from_slice(&self.next_observations[i * o..(i + 1) * o]);
            batch.terminals.push(self.terminals[i]);
        }
        batch.indices = indices;
        batch
    }

    /// A uniform sample of `n` slots (with replacement), weights 1.
    pub fn sample_uniform<R: Rng>(&self, n: usize, rng: &mut R) -> Batch {
        let indices = (0..n).map(|_| rng.random_range(0..self.len)).collect();
        self.gather(indices, vec![1.0; n])
    }
}

/// A binary tree of sums over `capacity` leaves: set a leaf, find the leaf where a prefix sum
/// falls, both in O(log n).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SumTree {
    leaves: usize,
    /// Heap layout: node k has children 2k+1, 2k+2; leaves start at `leaves - 1`.
    nodes: Vec<f64>,
}

impl SumTree {
    /// A tree of `capacity` zero leaves.
    pub fn new(capacity: usize) -> Self {
        let leaves = capacity.next_power_of_two();
        Self {
            leaves,
            nodes: vec![0.0; 2 * leaves - 1],
        }
    }

    /// The sum of all leaves.
    pub fn total(&self) -> f64 {
        self.nodes[0]
    }

    /// Leaf `i`'s value.
    pub fn get(&self, i: usize) -> f64 {
        self.nodes[self.leaves - 1 + i]
    }

    /// Sets leaf `i` to `value` (>= 0) and updates the sums above it.
    pub fn set(&mut self, i: usize, value: f64) {
        let mut k = self.leaves - 1 + i;
        self.nodes[k] = value;
        while k > 0 {
            k = (k - 1) / 2;
            self.nodes[k] = self.nodes[2 * k + 1] + self.nodes[2 * k + 2];
        }
    }

    /// The leaf in which the prefix sum `mass` (in `[0, total)`) falls.
    pub fn find(&self, mut mass: f64) -> usize {
        let mut k = 0;
        while k < self.leaves - 1 {
            let left = 2 * k + 1;
            if mass < self.nodes[left] || self.nodes[left + 1] <= 0.0 {
                k = left;
            } else {
                mass -= self.nodes[left];
                k = left + 1;
            }
        }
        k - (self.leaves - 1)
    }
}

/// Settings of prioritized replay.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PrioritizedConfig {
    /// Priority exponent: sampling probability is proportional to priority^alpha.
    pub alpha: f64,
    /// Importance-weight exponent at the start; it is annealed linearly to 1 over training.
    pub beta_start: f64,
    /// Added to every priority so no transition is never sampled.
    pub epsilon: f64,
}

impl Default for PrioritizedConfig {
    fn default() -> Self {
        Self {
            alpha: 0.6,
            beta_start: 0.4,
            epsilon: 1e-6,
        }
    }
}

/// A replay buffer: uniform, or prioritized when built with a [`PrioritizedConfig`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Replay {
    /// The stored transitions.
    pub transitions: Transitions,
    prioritized: Option<(PrioritizedConfig, SumTree, f64)>,
}

impl Replay {
    /// A uniform buffer.
    pub fn uniform(obs_dim: usize, action_dim: usize, capacity: usize) -> Self {
        Self {
            transitions: Transitions::new(obs_dim, action_dim, capacity),
            prioritized: None,
        }
    }

    /// A prioritized buffer; new transitions get the largest priority seen so far.
    pub fn prioritized(
        obs_dim: usize,
        action_dim: usize,
        capacity: usize,
        config: PrioritizedConfig,
    ) -> Self {
        Self {
            transitions: Transitions::new(obs_dim, action_dim, capacity),
            prioritized: Some((config, SumTree::new(capacity), 1.0)),
        }
    }

    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.transitions.len()
    }

    /// Whether none are stored.
    pub fn is_empty(&self) -> bool {
        self.transitions.is_empty()
    }

    /// Stores a transition.
    pub fn push(
        &mut self,
        observation: &[f64],
        action: &[f64],
        reward: f64,
        next_observation: &[f64],
        terminated: bool,
    ) {
        let slot = self
            .transitions
            .push(observation, action, reward, next_observation, terminated);
        if let Some((config, tree, max_priority)) = &mut self.prioritized {
            tree.set(slot, max_priority.powf(config.alpha));
        }
    }

    /// A batch of `n`; `progress` in [0, 1] anneals the importance exponent to 1.
    pub fn sample<R: Rng>(&self, n: usize, progress: f64, rng: &mut R) -> Batch {
        let Some((config, tree, _)) = &self.prioritized else {
            return self.transitions.sample_uniform(n, rng);
        };
        let beta = config.beta_start + (1.0 - config.beta_start) * progress.clamp(0.0, 1.0);
        let total = tree.total();
        let len = self.transitions.len() as f64;
        // Stratified: one draw in each of n equal slices of the total mass.
        let indices: Vec<usize> = (0..n)
            .map(|k| {
                let mass = (k as f64 + rng.random::<f64>()) * total / n as f64;
                tree.find(mass.min(total * (1.0 - f64::EPSILON)))
                    .min(self.transitions.len() - 1)
            })
            .collect();
        let min_probability = indices
            .iter()
            .map(|&i| tree.get(i) / total)
            .fold(f64::INFINITY, f64::min);
        let max_weight = (len * min_probability).powf(-beta);
        let weights = indices
            .iter()
            .map(|&i| (len * tree.get(i) / total).powf(-beta) / max_weight)
            .collect();
        self.transitions.gather(indices, weights)
    }

    /// Sets the priorities of sampled slots (e.g. |TD error|); a no-op for uniform replay.
    pub fn update_priorities(&mut self, indices: &[usize], priorities: &[f64]) {
        if let Some((config, tree, max_priority)) = &mut self.prioritized {
            for (&i, &p) in indices.iter().zip(priorities) {
                let p = if p.is_finite() {
                    p.abs()
                } else {
                    *max_priority
                } + config.epsilon;
                *max_priority = max_priority.max(p);
                tree.set(i, p.powf(config.alpha));
            }
        }
    }
}

/// The scalar part of a saved buffer (the arrays go beside it as tensors).
#[derive(Serialize, Deserialize)]
struct SavedMeta {
    obs_dim: usize,
    action_dim: usize,
    capacity: usize,
    next: usize,
    len: usize,
    prioritized: Option<(PrioritizedConfig, f64)>,
}

const ARRAYS: [&str; 5] = [
    "observations",
    "actions",
    "rewards",
    "next_observations",
    "terminals",
];

impl Replay {
    fn arrays(&self) -> [&Vec<f64>; 5] {
        let t = &self.transitions;
        [
            &t.observations,
            &t.actions,
            &t.rewards,
            &t.next_observations,
            &t.terminals,
        ]
    }

    /// Writes the buffer to `path` as SafeTensors (f64 arrays, the scalars in the metadata).
    pub fn save(&self, path: &std::path::Path) -> crate::Result<()> {
        let io = |e: String| crate::Error::Io(format!("{}: {e}", path.display()));
        let t = &self.transitions;
        let meta = SavedMeta {
            obs_dim: t.obs_dim,
            action_dim: t.action_dim,
            capacity: t.capacity,
            next: t.next,
            len: t.len,
            prioritized: self.prioritized.as_ref().map(|(c, _, m)| (c.clone(), *m)),
        };
        let mut named: Vec<(&str, &Vec<f64>)> = ARRAYS.into_iter().zip(self.arrays()).collect();
        if let Some((_, tree, _)) = &self.prioritized {
            named.push(("priorities", &tree.nodes));
        }
        let bytes: Vec<(String, Vec<u8>, usize)> = named
            .iter()
            .map(|(name, values)| {
                let raw = values.iter().flat_map(|v| v.to_le_bytes()).collect();
                (name.to_string(), raw, values.len())
            })
            .collect();
        let views = bytes
            .iter()
            .map(|(name, raw, n)| {
                safetensors::tensor::TensorView::new(safetensors::Dtype::F64, vec![*n], raw)
                    .map(|view| (name.clone(), view))
                    .map_err(|e| io(e.to_string()))
            })
            .collect::<crate::Result<Vec<_>>>()?;
        let meta = serde_json::to_string(&meta).map_err(|e| io(e.to_string()))?;
        let info = std::collections::HashMap::from([("replay".to_string(), meta)]);
        safetensors::tensor::serialize_to_file(views, Some(info), path)
            .map_err(|e| io(e.to_string()))
    }

    /// Reads a buffer written by [`Replay::save`].
    pub fn load(path: &std::path::Path) -> crate::Result<Self> {
        let io = |e: String| crate::Error::Io(format!("{}: {e}", path.display()));
        let raw = std::fs::read(path).map_err(crate::error::io_at(path))?;
        let (_, header) =
            safetensors::SafeTensors::read_metadata(&raw).map_err(|e| io(e.to_string()))?;
        let meta: SavedMeta = header
            .metadata()
            .as_ref()
            .and_then(|m| m.get("replay"))
            .ok_or_else(|| io("no replay metadata".into()))
            .and_then(|m| serde_json::from_str(m).map_err(|e| io(e.to_string())))?;
        let tensors = safetensors::SafeTensors::deserialize(&raw).map_err(|e| io(e.to_string()))?;
        let array = |name: &str| -> crate::Result<Vec<f64>> {
            let view = tensors.tensor(name).map_err(|e| io(e.to_string()))?;
            if view.dtype() != safetensors::Dtype::F64 {
                return Err(io(format!("{name} is not f64")));
            }
            Ok(view
                .data()
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
                .collect())
        };
        let mut transitions = Transitions::new(meta.obs_dim, meta.action_dim, meta.capacity);
        transitions.next = meta.next;
        transitions.len = meta.len;
        transitions.observations = array(ARRAYS[0])?;
        transitions.actions = array(ARRAYS[1])?;
        transitions.rewards = array(ARRAYS[2])?;
        transitions.next_observations = array(ARRAYS[3])?;
        transitions.terminals = array(ARRAYS[4])?;
        let (o, a, n) = (meta.obs_dim, meta.action_dim, meta.len);
        let lengths = [
            transitions.observations.len() == n * o,
            transitions.actions.len() == n * a,
            transitions.rewards.len() == n,
            transitions.next_observations.len() == n * o,
            transitions.terminals.len() == n,
            n <= meta.capacity && meta.next < meta.capacity.max(1),
        ];
        if lengths.contains(&false) {
            return Err(io("array lengths do not fit the metadata".into()));
        }
        let prioritized = match meta.prioritized {
            None => None,
            Some((config, max_priority)) => {
                let mut tree = SumTree::new(meta.capacity);
                let nodes = array("priorities")?;
                if nodes.len() != tree.nodes.len() {
                    return Err(io("priorities do not fit the capacity".into()));
                }
                tree.nodes = nodes;
                Some((config, tree, max_priority))
            }
        };
        Ok(Self {
            transitions,
            prioritized,
        })
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    use super::*;

    #[test]
    fn td_targets_bootstrap_only_rows_that_did_not_terminate() {
        let mut ring = Transitions::new(1, 1, 2);
        ring.push(&[0.0], &[0.0], 1.0, &[1.0], false);
        ring.push(&[1.0], &[0.0], -2.0, &[2.0], true);
        let batch = ring.gather(vec![0, 1], vec![1.0; 2]);
        assert_eq!(batch.td_targets(0.5, &[4.0, 8.0]), vec![3.0, -2.0]);
    }

    #[test]
    fn the_ring_keeps_the_last_capacity_transitions() {
        let mut ring = Transitions::new(1, 1, 3);
        for k in 0..5 {
            let x = k as f64;
            ring.push(&[x], &[-x], x, &[x + 1.0], k == 4);
        }
        assert_eq!(ring.len(), 3);
        let all = ring.gather(vec![0, 1, 2], vec![1.0; 3]);
        // Slots 0 and 1 were overwritten by transitions 3 and 4.
        assert_eq!(all.observations, vec![3.0, 4.0, 2.0]);
        assert_eq!(all.actions, vec![-3.0, -4.0, -2.0]);
        assert_eq!(all.terminals, vec![0.0, 1.0, 0.0]);
    }

    #[test]
    fn a_saved_buffer_loads_back_equal() {
        let dir = std::env::temp_dir().join(format!("mtlhrl-replay-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        for mut replay in [
            Replay::uniform(2, 1, 3),
            Replay::prioritized(2, 1, 3, PrioritizedConfig::default()),
        ] {
            for k in 0..4 {
                let x = k as f64 * 0.1;
                replay.push(&[x, -x], &[x], -x, &[x, x], k % 2 == 0);
            }
            replay.update_priorities(&[1], &[7.5]);
            let path = dir.join("replay.safetensors");
            replay.save(&path).unwrap();
            assert_eq!(Replay::load(&path).unwrap(), replay);
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_sum_tree_finds_the_leaf_of_a_prefix_sum() {
        let mut tree = SumTree::new(5);
        for (i, v) in [1.0, 0.0, 2.0, 3.0, 4.0].into_iter().enumerate() {
            tree.set(i, v);
        }
        assert_eq!(tree.total(), 10.0);
        let want = [
            (0.0, 0),
            (0.99, 0),
            (1.0, 2),
            (2.99, 2),
            (3.0, 3),
            (5.99, 3),
            (6.0, 4),
            (9.99, 4),
        ];
        for (mass, leaf) in want {
            assert_eq!(tree.find(mass), leaf, "mass {mass}");
        }
    }

    #[test]
    fn prioritized_sampling_follows_the_priorities_and_weights_undo_it() {
        let config = PrioritizedConfig {
            alpha: 1.0,
            beta_start: 1.0,
            epsilon: 0.0,
        };
        let mut replay = Replay::prioritized(1, 1, 4, config);
        for k in 0..4 {
            replay.push(&[k as f64], &[0.0], 0.0, &[0.0], false);
        }
        replay.update_priorities(&[0, 1, 2, 3], &[1.0, 2.0, 3.0, 4.0]);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(0);
        let mut counts = [0usize; 4];
        let draws = 40_000;
        for _ in 0..draws / 100 {
            let batch = replay.sample(100, 0.0, &mut rng);
            for (&i, &w) in batch.indices.iter().zip(&batch.weights) {
                counts[i] += 1;
                // beta = 1: w_i = (N P_i)^-1 / max_j (N P_j)^-1 = P_min / P_i = 1 / priority_i here.
                assert!((w - 1.0 / (i as f64 + 1.0)).abs() < 1e-12);
            }
        }
        for (i, &c) in counts.iter().enumerate() {
            let p = (i as f64 + 1.0) / 10.0;
            // Stratified sampling is at least as tight as multinomial: 5 binomial standard
            // deviations, sqrt(n p (1-p)) <= 100 here, bound the count's error.
            let sd = (draws as f64 * p * (1.0 - p)).sqrt();
            assert!((c as f64 - draws as f64 * p).abs() < 5.0 * sd, "{counts:?}");
        }
    }
}
