//! The reader: structural scan, grammar, lowering, and the same tree on several threads.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    rayscene::fuzzing::parse(data);
});
