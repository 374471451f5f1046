//! Prints the cargo feature of every registered backend, one per line, in registry order
//! (`scripts/test.sh` loops over them): `cargo run -q -p rccs-backends --example backend-features`.

fn main() {
    for feature in rccs_backends::registry::features() {
        println!("{feature}");
    }
}
