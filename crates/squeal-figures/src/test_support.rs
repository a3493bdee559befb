//! Test helpers: a scratch folder per test, and checks that the files written are a
//! well-formed SVG document and a well-formed PNG image of the canvas size, written
//! identically twice (determinism).
//!
//! The PNG check reads the file as the PNG specification lays it out (ISO/IEC 15948:2004,
//! W3C PNG 2nd ed., sections 5.2-5.6, 11.2.2): the 8-byte signature, then chunks of
//! `length, type, data, CRC-32` with the CRC over type and data (ISO 3309 polynomial, as in
//! the specification's annex D), IHDR first with the width and height, at least one IDAT,
//! IEND last. No image crate is needed for that.

use super::output::{Canvas, Format};
use crate::error::Result;
use std::path::{Path, PathBuf};

/// An empty scratch folder for one test, removed when the test passes and kept after a
/// failure (to look at what was written): without that, every run left a dozen folders in
/// the system's temporary directory.
pub(crate) struct ScratchDir(PathBuf);

impl std::ops::Deref for ScratchDir {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for ScratchDir {
    fn drop(&mut self) {
        if !std::thread::panicking() {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }
}

/// An empty scratch folder for one test.
pub(crate) fn out_dir(name: &str) -> ScratchDir {
    let dir = std::env::temp_dir().join(format!("squeal-figures-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("creating a scratch folder");
    ScratchDir(dir)
}

/// The text contents of an SVG written by plotters (each `<text ...>` element holds its
/// text on a line of its own).
pub(crate) fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..t.find("</text>")?];
            Some(body.trim().to_string())
        })
        .collect()
}

/// Asserts that each of `wanted` is the whole text of some `<text>` element of `svg`.
pub(crate) fn assert_texts(svg: &str, wanted: &[&str]) {
    let texts = svg_texts(svg);
    for want in wanted {
        assert!(texts.iter().any(|t| t == want), "{want} missing: {texts:?}");
    }
}

/// CRC-32 of the PNG specification (annex D), bit by bit.
fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c ^= u32::from(b);
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    c ^ 0xffff_ffff
}

/// Width and height of a PNG after checking its structure.
pub(crate) fn png_dimensions(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    let mut at = 8;
    let mut types = Vec::new();
    let mut dims = None;
    while at < bytes.len() {
        let len = be(&bytes[at..]) as usize;
        let kind = &bytes[at + 4..at + 8];
        let data = &bytes[at + 8..at + 8 + len];
        let crc = be(&bytes[at + 8 + len..]);
        assert_eq!(
            crc,
            crc32(&bytes[at + 4..at + 8 + len]),
            "CRC of chunk {}",
            String::from_utf8_lossy(kind)
        );
        if kind == b"IHDR" {
            assert_eq!(len, 13, "IHDR length");
            dims = Some((be(data), be(&data[4..])));
            assert_eq!(data[8], 8, "bit depth");
        }
        types.push(kind.to_vec());
        at += 12 + len;
    }
    assert_eq!(at, bytes.len(), "chunks fill the file exactly");
    assert_eq!(
        types.first().map(Vec::as_slice),
        Some(&b"IHDR"[..]),
        "IHDR first"
    );
    assert_eq!(
        types.last().map(Vec::as_slice),
        Some(&b"IEND"[..]),
        "IEND last"
    );
    assert!(types.iter().any(|t| t == b"IDAT"), "image data present");
    dims.expect("IHDR read")
}

/// Renders with `write` into `dir` twice (SVG and PNG), checks both files and that the
/// second run wrote the same bytes, and returns the SVG text.
pub(crate) fn check_outputs(
    dir: &Path,
    canvas: Canvas,
    write: impl Fn(&Path, &[Format]) -> Result<Vec<PathBuf>>,
) -> String {
    let formats = [Format::Svg, Format::Png];
    let first = write(&dir.join("fig"), &formats).expect("figure written");
    assert_eq!(first, vec![dir.join("fig.svg"), dir.join("fig.png")]);
    let again = write(&dir.join("again"), &formats).expect("figure written again");
    let svg = std::fs::read_to_string(&first[0]).expect("SVG readable as UTF-8");
    let png = std::fs::read(&first[1]).expect("PNG readable");
    assert_eq!(
        svg.as_bytes(),
        std::fs::read(&again[0]).unwrap(),
        "SVG deterministic"
    );
    assert_eq!(png, std::fs::read(&again[1]).unwrap(), "PNG deterministic");
    // Sizes: a drawn figure with text is tens of kB; a blank canvas of this size would be
    // about 3 kB as PNG and under 1 kB as SVG.
    assert!(
        (4_000..8_000_000).contains(&svg.len()),
        "SVG size {}",
        svg.len()
    );
    assert!(
        (15_000..8_000_000).contains(&png.len()),
        "PNG size {}",
        png.len()
    );
    assert!(
        svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
        "SVG document"
    );
    assert!(svg.contains(&format!("width=\"{}\"", canvas.width_px)));
    assert_eq!(png_dimensions(&png), (canvas.width_px, canvas.height_px));
    svg
}

#[test]
fn crc32_matches_the_specification_check_value() {
    // The standard check value of CRC-32/ISO-HDLC: crc32("123456789") = 0xCBF43926.
    assert_eq!(crc32(b"123456789"), 0xcbf4_3926);
    // The IEND chunk of every PNG carries the CRC AE 42 60 82.
    assert_eq!(crc32(b"IEND"), 0xae42_6082);
}
