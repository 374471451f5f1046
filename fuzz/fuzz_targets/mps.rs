//! Fuzz target: the free-MPS reader never panics, and what it reads round-trips through the writer.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rccs_ir::mps::{read_mps_str, write_mps};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(model) = read_mps_str(text, "fuzz.mps") {
        let written = write_mps(&model);
        let again = read_mps_str(&written, "again.mps").expect("written MPS must read back");
        assert_eq!(again.num_vars(), model.num_vars());
        assert_eq!(again.num_rows(), model.num_rows());
    }
});
