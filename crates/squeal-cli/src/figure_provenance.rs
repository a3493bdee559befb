//! Provenance inside figures, so that a figure copied into a report can still be traced to
//! its scenario, hash, version and seed.
//!
//! SVG: a `<metadata>` element (SVG 1.1, section 21) right after the root element's start
//! tag, holding the provenance JSON as XML-escaped text. PNG: a `tEXt` chunk (PNG
//! specification, 2nd edition, 11.3.4.3: Latin-1 keyword, a NUL, Latin-1 text) with the
//! keyword `squeal-provenance`, inserted right after `IHDR`, which must come first; its CRC
//! is the PNG CRC-32 over the chunk type and data (specification, annex D).

use anyhow::{Result, bail};

/// The PNG text keyword that holds the provenance JSON.
pub const PNG_KEYWORD: &str = "squeal-provenance";

/// The figure file `bytes` of type `extension` (`svg` or `png`) with `provenance` inside.
pub fn with_provenance(extension: &str, bytes: &[u8], provenance: &str) -> Result<Vec<u8>> {
    match extension {
        "svg" => {
            let svg = std::str::from_utf8(bytes)
                .map_err(|_| anyhow::anyhow!("the SVG figure is not UTF-8 text"))?;
            Ok(svg_with_metadata(svg, provenance)?.into_bytes())
        }
        "png" => png_with_text(bytes, provenance),
        other => bail!("figure type {other:?}: only svg and png carry provenance"),
    }
}

/// `svg` with a `<metadata>` element holding `provenance` after the root start tag.
pub fn svg_with_metadata(svg: &str, provenance: &str) -> Result<String> {
    let Some(root) = svg.find("<svg") else {
        bail!("the figure is not an SVG document (no <svg> element)");
    };
    let Some(end) = svg[root..].find('>').map(|i| root + i + 1) else {
        bail!("the figure's <svg> start tag is not closed");
    };
    let escaped = provenance
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    Ok(format!(
        "{}\n<metadata id=\"squeal-provenance\">{escaped}</metadata>{}",
        &svg[..end],
        &svg[end..]
    ))
}

/// `png` with a `tEXt` chunk `squeal-provenance` after `IHDR`. Non-Latin-1 characters of
/// `provenance` are written as `?` (tEXt is Latin-1 only; the JSON is ASCII in practice).
pub fn png_with_text(png: &[u8], provenance: &str) -> Result<Vec<u8>> {
    const SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];
    // IHDR: 4-byte length (13), type, 13 bytes of data, 4-byte CRC.
    const IHDR_END: usize = 8 + 4 + 4 + 13 + 4;
    if png.len() < IHDR_END || png[..8] != SIGNATURE || &png[12..16] != b"IHDR" {
        bail!("the figure is not a PNG file starting with IHDR");
    }
    let mut data = Vec::with_capacity(PNG_KEYWORD.len() + 1 + provenance.len());
    data.extend_from_slice(PNG_KEYWORD.as_bytes());
    data.push(0);
    data.extend(
        provenance
            .chars()
            .map(|c| u8::try_from(u32::from(c)).unwrap_or(b'?')),
    );
    let length = u32::try_from(data.len())?;
    let mut chunk = Vec::with_capacity(data.len() + 12);
    chunk.extend_from_slice(&length.to_be_bytes());
    chunk.extend_from_slice(b"tEXt");
    chunk.extend_from_slice(&data);
    let crc = crc32(&chunk[4..]);
    chunk.extend_from_slice(&crc.to_be_bytes());
    let mut out = Vec::with_capacity(png.len() + chunk.len());
    out.extend_from_slice(&png[..IHDR_END]);
    out.extend_from_slice(&chunk);
    out.extend_from_slice(&png[IHDR_END..]);
    Ok(out)
}

/// CRC-32 of PNG (ISO 3309 / ITU-T V.42: reflected polynomial 0xEDB88320, initial and final
/// XOR 0xFFFFFFFF), bitwise: figures carry one short chunk, speed does not matter here.
fn crc32(bytes: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in bytes {
        crc ^= u32::from(b);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_matches_the_standard_check_value() {
        // The CRC-32 check value of "123456789" (Williams' catalogue; also zlib's crc32).
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        // IEND's CRC, as in every PNG file: AE 42 60 82.
        assert_eq!(crc32(b"IEND"), 0xAE42_6082);
    }

    #[test]
    fn svg_metadata_follows_the_root_tag_and_is_escaped() {
        let svg = "<?xml version=\"1.0\"?>\n<svg width=\"10\" height=\"10\"><rect/></svg>";
        let out = svg_with_metadata(svg, r#"{"scenario":"a<b & c"}"#).unwrap();
        assert!(out.contains(
            "<svg width=\"10\" height=\"10\">\n<metadata id=\"squeal-provenance\">{\"scenario\":\"a&lt;b &amp; c\"}</metadata><rect/>"
        ), "{out}");
        assert!(svg_with_metadata("<html/>", "{}").is_err());
    }

    #[test]
    fn png_text_chunk_is_well_formed() {
        // A minimal PNG: signature, IHDR (1x1 grey), IEND; chunk CRCs as a decoder checks them.
        let mut png = vec![0x89, b'P', b'N', b'G', b'\r', b'\n', 0x1a, b'\n'];
        let ihdr = [0, 0, 0, 1, 0, 0, 0, 1, 8, 0, 0, 0, 0];
        png.extend_from_slice(&13u32.to_be_bytes());
        let mut typed = b"IHDR".to_vec();
        typed.extend_from_slice(&ihdr);
        png.extend_from_slice(&typed);
        png.extend_from_slice(&crc32(&typed).to_be_bytes());
        png.extend_from_slice(&[0, 0, 0, 0, b'I', b'E', b'N', b'D', 0xAE, 0x42, 0x60, 0x82]);
        let out = png_with_text(&png, "{\"seed\":7}").unwrap();
        let at = 33;
        let len = u32::from_be_bytes(out[at..at + 4].try_into().unwrap()) as usize;
        assert_eq!(&out[at + 4..at + 8], b"tEXt");
        let data = &out[at + 8..at + 8 + len];
        assert_eq!(data, b"squeal-provenance\0{\"seed\":7}");
        let crc = u32::from_be_bytes(out[at + 8 + len..at + 12 + len].try_into().unwrap());
        assert_eq!(crc, crc32(&out[at + 4..at + 8 + len]));
        assert_eq!(&out[at + 12 + len..], &png[33..], "the rest is untouched");
        assert!(png_with_text(b"GIF89a", "{}").is_err());
    }
}
