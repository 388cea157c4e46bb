//! Reading and evaluation, as `rayscene check` does.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = rayscene::fuzzing::check(data);
});
