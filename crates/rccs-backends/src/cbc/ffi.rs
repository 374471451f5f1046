//! The CBC 2.10 C functions that `coin_cbc` 0.1.9 does not wrap (or wraps with a panic on unknown
//! values), and the raw `Cbc_Model*` they take.
//!
//! The node count (`Cbc_getNodeCount`), `Cbc_bestSolution`, `Cbc_setMIPStartI`, `Cbc_status` and
//! `Cbc_secondaryStatus` are declared here and called on the raw `Cbc_Model*`, read out of
//! `coin_cbc::raw::Model` (a one-field struct holding exactly that pointer; the dependency is pinned to
//! `=0.1.9` and a compile-time assertion checks the layout argument). Every call happens with the CBC
//! lock held (`lock.rs`), except `Cbc_getVersion`, which returns a compile-time constant string.

use coin_cbc::raw::Model;
use std::ffi::{c_char, c_int, CStr};
use std::mem::{align_of, size_of};

/// The opaque C `Cbc_Model` (only ever behind a pointer).
#[repr(C)]
pub(super) struct CbcModelC {
    _private: [u8; 0],
}

// Functions of the CBC 2.10 C interface (`/usr/include/coin/Cbc_C_Interface.h`) that `coin_cbc` 0.1.9
// does not wrap, or wraps with a panic on unknown values. All live in `libCbcSolver`, which `coin_cbc_sys`
// links.
#[link(name = "CbcSolver")]
extern "C" {
    /// `int Cbc_getNodeCount(Cbc_Model *model)`: nodes explored in the branch-and-bound tree.
    pub(super) fn Cbc_getNodeCount(model: *mut CbcModelC) -> c_int;
    /// `double *Cbc_bestSolution(Cbc_Model *model)`: best integer-feasible solution, or null.
    pub(super) fn Cbc_bestSolution(model: *mut CbcModelC) -> *const f64;
    /// `void Cbc_setMIPStartI(Cbc_Model *model, int count, const int colIdxs[], const double colValues[])`.
    pub(super) fn Cbc_setMIPStartI(
        model: *mut CbcModelC,
        count: c_int,
        col_idxs: *const c_int,
        col_values: *const f64,
    );
    /// `int Cbc_status(Cbc_Model *model)`: -1 unlaunched, 0 finished, 1 stopped, 2 abandoned, 5 user event.
    pub(super) fn Cbc_status(model: *mut CbcModelC) -> c_int;
    /// `int Cbc_secondaryStatus(Cbc_Model *model)`: see [`Secondary`].
    pub(super) fn Cbc_secondaryStatus(model: *mut CbcModelC) -> c_int;
    /// `const char *Cbc_getVersion(void)`: the compile-time version string.
    pub(super) fn Cbc_getVersion() -> *const c_char;
}

// `coin_cbc::raw::Model` 0.1.9 is `pub struct Model { m: *mut Cbc_Model }`. A struct whose size equals the
// size of its only field has that field at offset 0; this assertion makes the build fail if the layout
// ever stops being "exactly one pointer".
const _: () = assert!(
    size_of::<Model>() == size_of::<*mut CbcModelC>()
        && align_of::<Model>() == align_of::<*mut CbcModelC>()
);

/// The raw `Cbc_Model*` inside a `coin_cbc` model.
pub(super) fn raw_ptr(model: &Model) -> *mut CbcModelC {
    // SAFETY: `coin_cbc` 0.1.9 (pinned with `=0.1.9`) defines `raw::Model` as a struct with the single
    // field `m: *mut Cbc_Model`, and the assertion above checks that `Model` is exactly one pointer in
    // size and alignment, so its first (only) word is that pointer. `model` is a valid reference, so the
    // read is in bounds and aligned; the pointer is only used while `model` is alive (it is never freed
    // here: `Model`'s `Drop` does that).
    unsafe { std::ptr::read(std::ptr::from_ref(model).cast::<*mut CbcModelC>()) }
}

/// The linked CBC version, e.g. `2.10.8`.
pub(super) fn version() -> String {
    // SAFETY: `Cbc_getVersion` takes no arguments and returns a pointer to a static NUL-terminated
    // string literal (`CBC_VERSION`), valid for the life of the process; a null pointer is checked.
    unsafe {
        let p = Cbc_getVersion();
        if p.is_null() {
            return String::from("unknown");
        }
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}
