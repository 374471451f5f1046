//! The generic backend tests (`tests/common`) instantiated for good_lp's microlp.
#![cfg(feature = "good_lp")]

mod common;

use rccs_backends::good_lp_bridge::GoodLpBackend;

backend_tests! {
    make: GoodLpBackend::microlp(),
    name: "microlp",
    progress: false,
    skip: [
        observer_can_stop => "good_lp has no callback, so an observer's stop request cannot reach microlp \
            during a solve (measured: it runs on to its time limit)",
    ],
}

/// The unbounded LP gas11 (see `common::gas11_unbounded`).
#[test]
fn gas11_is_unbounded() {
    common::gas11_unbounded(&GoodLpBackend::microlp());
}
