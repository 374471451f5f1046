//! The backend registry: every backend of the project, compiled in or not, with its cargo feature,
//! constructor and capabilities as data. The CLI (`--backend`, `rccs backends`), the bench and
//! `scripts/test.sh` (through `cargo run -p rccs-backends --example backend-features`) read it;
//! [`BackendKind`] is a handle to one of its compiled-in entries.
//!
//! ```
//! use rccs_backends::registry::{self, BACKENDS};
//! // Every backend is listed, whichever features this build has ...
//! let names: Vec<&str> = BACKENDS.iter().map(|b| b.name).collect();
//! assert_eq!(names, ["highs", "cbc", "microlp", "bnb"]);
//! assert_eq!(registry::find("microlp").unwrap().feature, "good_lp");
//! // ... and says whether this build can construct it.
//! for b in &BACKENDS {
//!     assert_eq!(b.is_compiled(), b.kind().is_some());
//! }
//! ```

use crate::{Backend, BackendKind};
use serde::Serialize;

/// Builds a ready-to-use backend.
pub type Constructor = fn() -> Box<dyn Backend + Send + Sync>;

/// What a backend can do, as data (for the backend its registry constructor builds).
///
/// [`Capabilities::stops_on_request`], [`Capabilities::zero_objective_speeds_feasibility`],
/// [`Capabilities::node_limit`] and [`Capabilities::memory_limit`] are also what
/// [`Backend::honours_stop_requests`], [`Backend::zero_objective_speeds_feasibility`],
/// [`Backend::supports_node_limit`] and [`Backend::supports_memory_limit`] answer (a test checks
/// that they agree).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Capabilities {
    /// It polls stop requests while it solves, so an observer can end a running solve.
    pub stops_on_request: bool,
    /// It finds a first feasible point markedly sooner when the objective is zero (the plan
    /// pipeline's `feasibility` phase runs only on such backends).
    pub zero_objective_speeds_feasibility: bool,
    /// It uses [`SolveOptions::mip_start`](crate::SolveOptions::mip_start).
    pub mip_start: bool,
    /// Its reports carry a dual bound.
    pub reports_bound: bool,
    /// Its reports carry a node count.
    pub reports_nodes: bool,
    /// It hands every improving incumbent (with its solution) to the observer while it solves, not
    /// only the final one.
    pub live_incumbents: bool,
    /// It runs [`SolveOptions::threads`](crate::SolveOptions::threads) > 1 threads in parallel.
    pub parallel_threads: bool,
    /// It honours [`SolveOptions::node_limit`](crate::SolveOptions::node_limit) (`--node-limit`).
    pub node_limit: bool,
    /// It honours [`SolveOptions::memory_limit`](crate::SolveOptions::memory_limit)
    /// (`--memory-limit`).
    pub memory_limit: bool,
}

/// One registered backend.
#[derive(Debug)]
pub struct BackendInfo {
    /// The name `--backend` and [`BackendKind`]'s `FromStr` accept (`highs`, `microlp`, ...).
    pub name: &'static str,
    /// The cargo feature of `rccs-backends` that compiles it in (also a feature of `rccs`,
    /// `rccs-cli` and `rccs-bench`, which forward it).
    pub feature: &'static str,
    /// What it is, in a few words.
    pub summary: &'static str,
    /// What building it needs.
    pub needs: &'static str,
    /// What it can do.
    pub capabilities: Capabilities,
    constructor: Option<Constructor>,
}

impl BackendInfo {
    /// Whether this build has the backend (its feature is enabled).
    pub fn is_compiled(&self) -> bool {
        self.constructor.is_some()
    }

    /// A new backend, if this build has it.
    pub fn backend(&self) -> Option<Box<dyn Backend + Send + Sync>> {
        self.constructor.map(|make| make())
    }

    /// The handle of this entry, if this build has it.
    pub fn kind(&'static self) -> Option<BackendKind> {
        self.constructor.map(|make| BackendKind::new(self, make))
    }
}

/// `Some(constructor)` when `feature` is enabled, else `None` (the expression is then not
/// compiled, so it may name a module that only exists with the feature).
macro_rules! constructor {
    ($feature:literal, $make:expr) => {{
        #[cfg(feature = $feature)]
        let make: Option<Constructor> = Some(|| Box::new($make));
        #[cfg(not(feature = $feature))]
        let make: Option<Constructor> = None;
        make
    }};
}

/// Every backend, in order of preference (the first compiled-in one is the default).
pub static BACKENDS: [BackendInfo; 4] = [
    BackendInfo {
        name: "highs",
        feature: "highs",
        summary: "HiGHS, compiled from source by highs-sys",
        needs: "cmake, a C++ compiler, libclang",
        capabilities: Capabilities {
            stops_on_request: true,
            zero_objective_speeds_feasibility: true,
            mip_start: true,
            reports_bound: true,
            reports_nodes: true,
            live_incumbents: true,
            parallel_threads: true,
            node_limit: true,
            memory_limit: false,
        },
        constructor: constructor!("highs", crate::highs::HighsBackend),
    },
    BackendInfo {
        name: "cbc",
        feature: "cbc",
        summary: "COIN-OR CBC 2.10 from the system, serial search",
        needs: "the system libCbc, Debian's coinor-libcbc-dev",
        capabilities: Capabilities {
            stops_on_request: false,
            zero_objective_speeds_feasibility: false,
            mip_start: true,
            reports_bound: true,
            reports_nodes: true,
            live_incumbents: false,
            parallel_threads: false,
            node_limit: true,
            memory_limit: false,
        },
        constructor: constructor!("cbc", crate::cbc::CbcBackend),
    },
    BackendInfo {
        name: "microlp",
        feature: "good_lp",
        summary: "good_lp bridge with microlp (pure Rust)",
        needs: "nothing",
        capabilities: Capabilities {
            stops_on_request: false,
            zero_objective_speeds_feasibility: false,
            mip_start: true,
            reports_bound: false,
            reports_nodes: false,
            live_incumbents: false,
            parallel_threads: false,
            node_limit: false,
            memory_limit: false,
        },
        constructor: constructor!("good_lp", crate::good_lp_bridge::GoodLpBackend::microlp()),
    },
    BackendInfo {
        name: "bnb",
        feature: "bnb",
        summary: "in-house branch-and-bound on clarabel LP relaxations (pure Rust)",
        needs: "nothing",
        capabilities: Capabilities {
            stops_on_request: true,
            zero_objective_speeds_feasibility: false,
            mip_start: true,
            reports_bound: true,
            reports_nodes: true,
            live_incumbents: true,
            parallel_threads: true,
            node_limit: true,
            memory_limit: true,
        },
        constructor: constructor!("bnb", crate::bnb::BnbBackend::default()),
    },
];

/// The registered backend called `name` (exact, lower case), compiled in or not.
pub fn find(name: &str) -> Option<&'static BackendInfo> {
    BACKENDS.iter().find(|b| b.name == name)
}

/// The distinct cargo features of the registered backends, in registry order.
pub fn features() -> Vec<&'static str> {
    let mut out: Vec<&'static str> = Vec::new();
    for b in &BACKENDS {
        if !out.contains(&b.feature) {
            out.push(b.feature);
        }
    }
    out
}

/// The number of compiled-in backends (for [`BackendKind::ALL`]).
pub(crate) const fn count_compiled() -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < BACKENDS.len() {
        if BACKENDS[i].constructor.is_some() {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The handles of the compiled-in backends, in registry order (`N` = [`count_compiled`]).
pub(crate) const fn compiled<const N: usize>() -> [BackendKind; N] {
    // The first compiled-in entry fills the array before the loop overwrites it (a build has at
    // least one backend: see the `compile_error!` in lib.rs).
    let mut first = 0;
    while BACKENDS[first].constructor.is_none() {
        first += 1;
    }
    let Some(make) = BACKENDS[first].constructor else {
        panic!("no compiled-in backend")
    };
    let mut out = [BackendKind::new(&BACKENDS[first], make); N];
    let (mut i, mut k) = (0, 0);
    while i < BACKENDS.len() {
        if let Some(make) = BACKENDS[i].constructor {
            out[k] = BackendKind::new(&BACKENDS[i], make);
            k += 1;
        }
        i += 1;
    }
    out
}

/// The handle of the compiled-in backend `name`; a compile-time error when it is missing.
pub(crate) const fn named(name: &str) -> BackendKind {
    let mut i = 0;
    while i < BACKENDS.len() {
        if eq(BACKENDS[i].name, name) {
            if let Some(make) = BACKENDS[i].constructor {
                return BackendKind::new(&BACKENDS[i], make);
            }
        }
        i += 1;
    }
    panic!("no compiled-in backend of that name")
}

const fn eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_features_are_unique() {
        let mut names: Vec<&str> = BACKENDS.iter().map(|b| b.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), BACKENDS.len());
        assert_eq!(features(), ["highs", "cbc", "good_lp", "bnb"]);
        assert!(find("HiGHS").is_none(), "find is exact");
    }

    #[test]
    fn the_compiled_set_follows_the_features() {
        assert_eq!(
            find("highs").unwrap().is_compiled(),
            cfg!(feature = "highs")
        );
        assert_eq!(find("cbc").unwrap().is_compiled(), cfg!(feature = "cbc"));
        assert_eq!(
            find("microlp").unwrap().is_compiled(),
            cfg!(feature = "good_lp")
        );
        assert_eq!(find("bnb").unwrap().is_compiled(), cfg!(feature = "bnb"));
        let compiled: Vec<&str> = BACKENDS
            .iter()
            .filter(|b| b.is_compiled())
            .map(|b| b.name)
            .collect();
        let all: Vec<&str> = BackendKind::ALL.iter().map(|k| k.as_str()).collect();
        assert_eq!(all, compiled);
    }

    /// The trait's answers are the registry's data.
    #[test]
    fn capabilities_agree_with_the_backends() {
        for kind in BackendKind::ALL {
            let b = kind.backend();
            let c = kind.capabilities();
            assert_eq!(b.honours_stop_requests(), c.stops_on_request, "{kind}");
            assert_eq!(
                b.zero_objective_speeds_feasibility(),
                c.zero_objective_speeds_feasibility,
                "{kind}"
            );
            assert_eq!(b.supports_node_limit(), c.node_limit, "{kind}");
            assert_eq!(b.supports_memory_limit(), c.memory_limit, "{kind}");
        }
    }
}
