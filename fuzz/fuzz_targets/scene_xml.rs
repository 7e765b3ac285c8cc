//! Fuzzes the Mitsuba XML loader: any input is loaded or refused with an error, never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::path::Path;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = caustic::loader::load_scene_str(text, Path::new("/nonexistent/fuzz.xml"), &[]);
    }
});
