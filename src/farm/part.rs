//! The part file: the exact sums of a sample range of a render, with what identifies the render.
//!
//! Layout (little-endian):
//!
//! | bytes | field |
//! |---|---|
//! | 8 | magic `CAUSTPRT` |
//! | 4 | format version ([`FORMAT_VERSION`]) |
//! | 8 | payload length in bytes |
//! | 4 | CRC-32 (IEEE) of the payload |
//! | payload | identity text (`u32` length, UTF-8); first sample, end sample, the render's spp (`u32`); terms mask, pixel format (`u8`); rays, NaN samples, clamped samples (`u64`), largest sample (`f32`); seconds spent (`f64`, from version 2 on); the film's sums ([`Film::encode_sums`]) |
//!
//! Version 1 files (without the seconds) are still read, with 0 seconds.

use super::RenderIdentity;
use crate::film::PixelFormat;
use crate::film::{Film, SumsError};
use crate::render::RenderStats;
use std::io::Write;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The first bytes of every part file.
pub const MAGIC: [u8; 8] = *b"CAUSTPRT";
/// The part format this build reads and writes.
pub const FORMAT_VERSION: u32 = 2;
/// The oldest part format this build reads.
const OLDEST_VERSION: u32 = 1;
const HEADER: usize = 8 + 4 + 8 + 4;

/// The sums of samples `range` of a render.
#[derive(Clone, Debug)]
pub struct Part {
    /// The render it belongs to.
    pub identity: RenderIdentity,
    /// The samples it holds.
    pub range: Range<u32>,
    /// The whole render's samples per pixel.
    pub spp: u32,
    /// The five-term integrator's rendered terms (bit `i` for term `i + 1`), 0 for the others.
    pub terms: u8,
    /// The channels the image is written with.
    pub pixel_format: PixelFormat,
    /// Rays, NaN samples, clamped samples and the largest sample of the range (its times are in `seconds`).
    pub stats: RenderStats,
    /// Wall-clock seconds the processes that rendered the range spent, loading and photon passes included
    /// (summed over a resumed render's runs and over merged parts); not part of the image.
    pub seconds: f64,
    /// The exact sums.
    pub film: Film,
}

/// What is wrong with a part file.
#[derive(Debug, thiserror::Error)]
pub enum PartProblem {
    /// It could not be read or written.
    #[error("{0}")]
    Io(String),
    /// It does not start with [`MAGIC`].
    #[error("not a caustic part file (bad magic)")]
    Magic,
    /// It has another format version.
    #[error("part format version {0}, this caustic reads versions {OLDEST_VERSION} to {FORMAT_VERSION}")]
    Version(u32),
    /// It is shorter or longer than its header says.
    #[error("truncated or extended: the header announces {announced} payload bytes, the file has {found}")]
    Length {
        /// Bytes the header announces.
        announced: u64,
        /// Bytes present.
        found: u64,
    },
    /// The payload's checksum does not match.
    #[error("corrupted: checksum {found:08x}, the header says {expected:08x}")]
    Checksum {
        /// The header's.
        expected: u32,
        /// The payload's.
        found: u32,
    },
    /// The payload does not decode.
    #[error("invalid contents: {0}")]
    Contents(String),
    /// The film sums do not decode.
    #[error("{0}")]
    Sums(#[from] SumsError),
}

/// A part file that could not be read or written.
#[derive(Debug, thiserror::Error)]
#[error("{}: {problem}", path.display())]
pub struct PartError {
    /// The part file.
    pub path: PathBuf,
    /// What is wrong.
    pub problem: PartProblem,
}

fn format_code(f: PixelFormat) -> u8 {
    match f {
        PixelFormat::Luminance => 0,
        PixelFormat::LuminanceAlpha => 1,
        PixelFormat::Rgb => 2,
        PixelFormat::Rgba => 3,
        PixelFormat::Xyz => 4,
        PixelFormat::Xyza => 5,
    }
}

fn format_of(code: u8) -> Option<PixelFormat> {
    [
        PixelFormat::Luminance,
        PixelFormat::LuminanceAlpha,
        PixelFormat::Rgb,
        PixelFormat::Rgba,
        PixelFormat::Xyz,
        PixelFormat::Xyza,
    ]
    .get(code as usize)
    .copied()
}

impl Part {
    /// The whole file: header and payload.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut p = Vec::new();
        let id = self.identity.to_text();
        p.extend_from_slice(&(id.len() as u32).to_le_bytes());
        p.extend_from_slice(id.as_bytes());
        for v in [self.range.start, self.range.end, self.spp] {
            p.extend_from_slice(&v.to_le_bytes());
        }
        p.extend_from_slice(&[self.terms, format_code(self.pixel_format)]);
        for v in [self.stats.rays, self.stats.nan_samples, self.stats.clamped_samples] {
            p.extend_from_slice(&v.to_le_bytes());
        }
        p.extend_from_slice(&self.stats.max_sample.to_bits().to_le_bytes());
        p.extend_from_slice(&self.seconds.to_bits().to_le_bytes());
        self.film.encode_sums(&mut p);
        let mut out = Vec::with_capacity(HEADER + p.len());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(p.len() as u64).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&p).to_le_bytes());
        out.extend_from_slice(&p);
        out
    }

    /// Decodes a whole file, checking magic, version, length and checksum before the contents.
    pub fn from_bytes(bytes: &[u8]) -> Result<Part, PartProblem> {
        if bytes.len() < 8 || bytes[..8] != MAGIC {
            return Err(PartProblem::Magic);
        }
        if bytes.len() < HEADER {
            return Err(PartProblem::Contents(format!(
                "truncated: the {HEADER}-byte header ends at {} bytes",
                bytes.len()
            )));
        }
        let mut r = Reader(&bytes[8..]);
        let version = r.u32()?;
        if !(OLDEST_VERSION..=FORMAT_VERSION).contains(&version) {
            return Err(PartProblem::Version(version));
        }
        let announced = r.u64()?;
        let expected = r.u32()?;
        let payload = &bytes[HEADER..];
        if announced != payload.len() as u64 {
            return Err(PartProblem::Length { announced, found: payload.len() as u64 });
        }
        let found = crc32fast::hash(payload);
        if found != expected {
            return Err(PartProblem::Checksum { expected, found });
        }
        let mut r = Reader(payload);
        let id_len = r.u32()? as usize;
        let text = std::str::from_utf8(r.take(id_len)?)
            .map_err(|_| PartProblem::Contents("the identity is not UTF-8".into()))?;
        let identity = RenderIdentity::from_text(text)
            .ok_or_else(|| PartProblem::Contents("the identity is not `key: value` lines".into()))?;
        let (start, end, spp) = (r.u32()?, r.u32()?, r.u32()?);
        if start >= end || end > spp {
            return Err(PartProblem::Contents(format!("sample range {start}..{end} of a {spp}-spp render")));
        }
        if identity.get("spp") != Some(spp.to_string().as_str()) {
            return Err(PartProblem::Contents(format!("the identity's spp is not the header's {spp}")));
        }
        let (terms, code) = (r.u8()?, r.u8()?);
        let pixel_format = format_of(code).ok_or_else(|| PartProblem::Contents(format!("pixel format {code}")))?;
        let (rays, nan_samples, clamped_samples) = (r.u64()?, r.u64()?, r.u64()?);
        let max_sample = f32::from_bits(r.u32()?);
        let stats = RenderStats { rays, nan_samples, clamped_samples, max_sample, ..RenderStats::default() };
        let seconds = if version >= 2 { f64::from_bits(r.u64()?) } else { 0.0 };
        let film = Film::decode_sums(r.0)?;
        if film.spp != (end - start) as u64 {
            return Err(PartProblem::Contents(format!("{} samples per pixel for range {start}..{end}", film.spp)));
        }
        Ok(Part { identity, range: start..end, spp, terms, pixel_format, stats, seconds, film })
    }

    /// Reads and checks the part file `path`.
    pub fn read(path: &Path) -> Result<Part, PartError> {
        let err = |problem| PartError { path: path.to_path_buf(), problem };
        let bytes = std::fs::read(path).map_err(|e| err(PartProblem::Io(e.to_string())))?;
        Part::from_bytes(&bytes).map_err(err)
    }

    /// Writes the part to `path` atomically: to a temporary file beside it, synced, then renamed.
    pub fn write(&self, path: &Path) -> Result<(), PartError> {
        let err = |e: std::io::Error| PartError { path: path.to_path_buf(), problem: PartProblem::Io(e.to_string()) };
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
        let result = std::fs::File::create(&tmp)
            .and_then(|mut f| f.write_all(&self.to_bytes()).and_then(|()| f.sync_all()))
            .and_then(|()| std::fs::rename(&tmp, path));
        if result.is_err() {
            let _ = std::fs::remove_file(&tmp);
        }
        result.map_err(err)
    }
}

/// Reads little-endian values off the front of a byte slice.
struct Reader<'a>(&'a [u8]);

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], PartProblem> {
        if self.0.len() < n {
            return Err(PartProblem::Contents("the payload ends early".into()));
        }
        let (head, rest) = self.0.split_at(n);
        self.0 = rest;
        Ok(head)
    }

    fn u8(&mut self) -> Result<u8, PartProblem> {
        Ok(self.take(1)?[0])
    }

    fn u32(&mut self) -> Result<u32, PartProblem> {
        let mut a = [0; 4];
        a.copy_from_slice(self.take(4)?);
        Ok(u32::from_le_bytes(a))
    }

    fn u64(&mut self) -> Result<u64, PartProblem> {
        let mut a = [0; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
}
