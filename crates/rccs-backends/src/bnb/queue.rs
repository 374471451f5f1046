//! The node queue: best-bound order with depth-first plunging, and the search limits.
//!
//! Open nodes sit in a binary heap ordered by bound (ties by creation id, so the order is
//! deterministic). After a node branches, its preferred child is put on the *plunge* list when its
//! bound is close enough to the best bound (always, while no incumbent exists), so the search dives
//! depth-first towards solutions and returns to best-bound order when a plunge gets too expensive.
//! Nodes whose bound reaches the cutoff are discarded; the smallest discarded bound is kept so the
//! reported global bound stays valid.

use super::domain::BoundChange;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::time::Instant;

/// How the parent branched to create a node (for pseudocost updates).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BranchInfo {
    /// Branching variable.
    pub var: usize,
    /// Up branch (else down).
    pub up: bool,
    /// Distance from the parent's LP value to the new bound.
    pub dist: f64,
    /// The parent's LP objective.
    pub parent_obj: f64,
}

/// An open node: bound changes from the root and a safe bound inherited from its parent.
#[derive(Debug, Clone)]
pub(crate) struct Node {
    /// Creation order (deterministic).
    pub id: u64,
    /// Depth in the tree (root 0).
    pub depth: u32,
    /// Safe lower bound on the node's objective.
    pub bound: f64,
    /// Bound changes from the root.
    pub changes: Vec<BoundChange>,
    /// How the node was created.
    pub branch: Option<BranchInfo>,
}

struct Item(Node);

impl PartialEq for Item {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Item {
    fn cmp(&self, other: &Self) -> Ordering {
        // Max-heap: the smallest bound (then the smallest id) is the greatest item.
        other
            .0
            .bound
            .total_cmp(&self.0.bound)
            .then(other.0.id.cmp(&self.0.id))
    }
}

/// The memory one open node holds: the node itself and its bound changes.
fn node_bytes(node: &Node) -> u64 {
    (std::mem::size_of::<Item>() + node.changes.capacity() * std::mem::size_of::<BoundChange>())
        as u64
}

/// Open nodes in best-bound order plus the plunge list.
#[derive(Default)]
pub(crate) struct NodeQueue {
    heap: BinaryHeap<Item>,
    plunge: Vec<Node>,
    /// Smallest bound among nodes discarded by the cutoff (`+inf` if none).
    pub pruned_min: f64,
    /// The memory the open nodes hold ([`node_bytes`] summed).
    bytes: u64,
}

impl NodeQueue {
    /// An empty queue.
    pub fn new() -> Self {
        NodeQueue {
            heap: BinaryHeap::new(),
            plunge: Vec::new(),
            pruned_min: f64::INFINITY,
            bytes: 0,
        }
    }

    /// The memory the open nodes hold, in bytes (nodes and their bound changes; the containers'
    /// spare capacity not counted).
    pub fn bytes(&self) -> u64 {
        self.bytes
    }

    /// Number of open nodes.
    pub fn len(&self) -> usize {
        self.heap.len() + self.plunge.len()
    }

    /// True without open nodes.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Adds a node to best-bound order.
    pub fn push(&mut self, node: Node) {
        self.bytes += node_bytes(&node);
        self.heap.push(Item(node));
    }

    /// Adds a node to the plunge list (taken first by the next [`NodeQueue::take`]).
    pub fn push_plunge(&mut self, node: Node) {
        self.bytes += node_bytes(&node);
        self.plunge.push(node);
    }

    /// Smallest bound of the open nodes (`+inf` when empty).
    pub fn best_bound(&self) -> f64 {
        let h = self.heap.peek().map_or(f64::INFINITY, |i| i.0.bound);
        self.plunge.iter().fold(h, |a, n| a.min(n.bound))
    }

    /// Discards every open node whose bound is at or above `cutoff`, remembering the smallest.
    pub fn prune(&mut self, cutoff: f64) {
        let mut kept = Vec::with_capacity(self.heap.len());
        let mut changed = false;
        for item in std::mem::take(&mut self.heap).into_vec() {
            if item.0.bound >= cutoff {
                self.pruned_min = self.pruned_min.min(item.0.bound);
                changed = true;
            } else {
                kept.push(item);
            }
        }
        self.heap = BinaryHeap::from(kept);
        let _ = changed;
        let mut plunge = Vec::with_capacity(self.plunge.len());
        for n in std::mem::take(&mut self.plunge) {
            if n.bound >= cutoff {
                self.pruned_min = self.pruned_min.min(n.bound);
            } else {
                plunge.push(n);
            }
        }
        self.plunge = plunge;
        self.bytes = self.heap.iter().map(|i| node_bytes(&i.0)).sum::<u64>()
            + self.plunge.iter().map(node_bytes).sum::<u64>();
    }

    /// Takes up to `k` nodes: the plunge list first (in order), then best bound. Plunge nodes not
    /// taken go back to best-bound order.
    pub fn take(&mut self, k: usize) -> Vec<Node> {
        let mut out: Vec<Node> = Vec::with_capacity(k);
        for n in std::mem::take(&mut self.plunge) {
            if out.len() < k {
                out.push(n);
            } else {
                self.heap.push(Item(n));
            }
        }
        while out.len() < k {
            match self.heap.pop() {
                Some(Item(n)) => out.push(n),
                None => break,
            }
        }
        let taken: u64 = out.iter().map(node_bytes).sum();
        self.bytes = self.bytes.saturating_sub(taken);
        out
    }
}

/// Search limits besides the recorder's deadline and stop requests.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Limits {
    /// Stop after this many nodes.
    pub nodes: Option<u64>,
    /// Stop when the relative gap is at most this.
    pub gap: f64,
    /// Wall-clock deadline.
    pub deadline: Option<Instant>,
    /// Stop once the open nodes hold more than this many bytes ([`NodeQueue::bytes`]).
    pub memory: Option<u64>,
}

impl Limits {
    /// True once `nodes` have been evaluated or the deadline has passed.
    pub fn reached(&self, nodes: u64) -> bool {
        self.nodes.is_some_and(|l| nodes >= l) || self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    /// True once the open nodes of `queue` hold more than the memory limit.
    pub fn memory_reached(&self, queue: &NodeQueue) -> bool {
        self.memory.is_some_and(|m| queue.bytes() > m)
    }

    /// True when `incumbent` and `bound` (internal, minimisation) are within the relative gap, or
    /// within `1e-9 · max(1, |incumbent|)` (the pruning tolerance; it matters for objectives near 0).
    pub fn gap_closed(&self, incumbent: Option<f64>, bound: f64) -> bool {
        match incumbent {
            Some(inc) if bound.is_finite() => {
                let diff = inc - bound;
                diff <= (self.gap * inc.abs()).max(1e-9 * inc.abs().max(1.0))
            }
            Some(_) => bound == f64::INFINITY,
            None => false,
        }
    }
}
