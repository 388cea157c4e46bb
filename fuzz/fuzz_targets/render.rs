//! Reading, evaluation, and a render at 8x6 of every scene that loads.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = rayscene::fuzzing::render(data);
});
