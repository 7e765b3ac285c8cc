//! Mitsuba's `serialized` meshes: a file of zlib-compressed shapes with a table of their offsets at its end
//! (the format of Mitsuba 0.6's documentation, versions 3 and 4). Positions, optional vertex normals and
//! texture coordinates (stored as they are: Mitsuba 3's `serialized.cpp` has no `flip_tex_coords`) and
//! vertex colours (skipped), in single or double precision, with 32- or 64-bit indices.

use crate::geometry::TriangleMesh;
use flate2::read::ZlibDecoder;
use glam::{Vec2, Vec3};
use std::io::Read;
use std::path::Path;

/// The file's magic number.
const FORMAT: u16 = 0x041C;
const HAS_NORMALS: u32 = 0x0001;
const HAS_TEXCOORDS: u32 = 0x0002;
const HAS_COLORS: u32 = 0x0008;
const SINGLE: u32 = 0x1000;
const DOUBLE: u32 = 0x2000;
/// The largest vertex or triangle count accepted (a guard against corrupt counts before allocating).
const MAX_COUNT: u64 = 1 << 31;

/// Reads shape `index` of a serialized file in object space.
pub(crate) fn read_serialized(path: &Path, index: u32) -> Result<TriangleMesh, String> {
    let name = path.display();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read mesh file \"{name}\": {e}"))?;
    parse(&bytes, index).map_err(|m| format!("serialized file \"{name}\": {m}"))
}

fn le_u16(b: &[u8], at: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(at..at + 2)?.try_into().ok()?))
}

fn le_u32(b: &[u8], at: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(at..at + 4)?.try_into().ok()?))
}

fn le_u64(b: &[u8], at: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(at..at + 8)?.try_into().ok()?))
}

fn parse(bytes: &[u8], index: u32) -> Result<TriangleMesh, String> {
    if bytes.len() < 8 || le_u16(bytes, 0) != Some(FORMAT) {
        return Err("not a serialized mesh (bad magic number)".into());
    }
    let version = le_u16(bytes, 2).unwrap_or(0);
    if !(3..=4).contains(&version) {
        return Err(format!("unsupported version {version} (expected 3 or 4)"));
    }
    // The last four bytes count the shapes; before them, one offset per shape (u64 in version 4, u32 in 3).
    let count = le_u32(bytes, bytes.len() - 4).ok_or("truncated")? as usize;
    let width = if version == 4 { 8 } else { 4 };
    let table = bytes
        .len()
        .checked_sub(4 + count.checked_mul(width).ok_or("corrupt shape table")?)
        .ok_or("corrupt shape table")?;
    if index as usize >= count {
        return Err(format!("shape_index {index} is out of range: the file holds {count} shape(s)"));
    }
    let at = table + index as usize * width;
    let offset = if version == 4 { le_u64(bytes, at) } else { le_u32(bytes, at).map(u64::from) };
    let offset = offset.ok_or("corrupt shape table")? as usize;
    // Each shape starts with the magic number and version again, then its zlib stream.
    if offset + 4 > table || le_u16(bytes, offset) != Some(FORMAT) {
        return Err(format!("shape {index} does not start where the table says"));
    }
    let mut z = ZlibDecoder::new(&bytes[offset + 4..table]);
    let mut s = Stream { z: &mut z };
    let flags = s.u32()?;
    if version == 4 {
        // The shape's name, null-terminated.
        while s.bytes::<1>()?[0] != 0 {}
    }
    let vertices = s.u64()?;
    let triangles = s.u64()?;
    if vertices > MAX_COUNT || triangles > MAX_COUNT || vertices == 0 || triangles == 0 {
        return Err(format!("shape {index} has {vertices} vertices and {triangles} triangles"));
    }
    let double = match flags & (SINGLE | DOUBLE) {
        SINGLE => false,
        DOUBLE => true,
        _ => return Err(format!("shape {index} gives no single- or double-precision flag")),
    };
    let real = |s: &mut Stream| -> Result<f32, String> {
        if double {
            s.f64().map(|v| v as f32)
        } else {
            s.f32()
        }
    };
    let vec3 = |s: &mut Stream| -> Result<Vec3, String> { Ok(Vec3::new(real(s)?, real(s)?, real(s)?)) };
    let mut mesh = TriangleMesh::default();
    for _ in 0..vertices {
        mesh.positions.push(vec3(&mut s)?);
    }
    if flags & HAS_NORMALS != 0 {
        mesh.normals = Some((0..vertices).map(|_| vec3(&mut s)).collect::<Result<_, _>>()?);
    }
    if flags & HAS_TEXCOORDS != 0 {
        let uv = |s: &mut Stream| -> Result<Vec2, String> { Ok(Vec2::new(real(s)?, real(s)?)) };
        mesh.uvs = Some((0..vertices).map(|_| uv(&mut s)).collect::<Result<_, _>>()?);
    }
    if flags & HAS_COLORS != 0 {
        for _ in 0..3 * vertices {
            real(&mut s)?;
        }
    }
    let wide = vertices > u32::MAX as u64;
    for _ in 0..triangles {
        let mut t = [0u32; 3];
        for v in &mut t {
            let i = if wide { s.u64()? } else { s.u32()? as u64 };
            if i >= vertices {
                return Err(format!("a triangle refers to vertex {i}, but only {vertices} are defined"));
            }
            *v = i as u32;
        }
        mesh.indices.push(t);
    }
    Ok(mesh)
}

/// Little-endian values from the decompressed stream.
struct Stream<'a, 'b> {
    z: &'a mut ZlibDecoder<&'b [u8]>,
}

impl Stream<'_, '_> {
    fn bytes<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let mut b = [0u8; N];
        self.z.read_exact(&mut b).map_err(|e| format!("corrupt or truncated shape data ({e})"))?;
        Ok(b)
    }

    fn u32(&mut self) -> Result<u32, String> {
        self.bytes().map(u32::from_le_bytes)
    }

    fn u64(&mut self) -> Result<u64, String> {
        self.bytes().map(u64::from_le_bytes)
    }

    fn f32(&mut self) -> Result<f32, String> {
        self.bytes().map(f32::from_le_bytes)
    }

    fn f64(&mut self) -> Result<f64, String> {
        self.bytes().map(f64::from_le_bytes)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use flate2::write::ZlibEncoder;
    use std::io::Write;

    /// Positions, optional normals and triangles of one shape.
    type Shape = (Vec<Vec3>, Option<Vec<Vec3>>, Vec<[u32; 3]>);

    /// A version-4 file of `shapes`, single precision.
    pub(crate) fn write(shapes: &[Shape]) -> Vec<u8> {
        write_with_uvs(shapes, None)
    }

    /// [`write`], every shape with the texture coordinates `uvs` when given.
    fn write_with_uvs(shapes: &[Shape], uvs: Option<&[Vec2]>) -> Vec<u8> {
        let mut out = Vec::new();
        let mut offsets = Vec::new();
        for (p, n, t) in shapes {
            offsets.push(out.len() as u64);
            out.extend(FORMAT.to_le_bytes());
            out.extend(4u16.to_le_bytes());
            let mut raw = Vec::new();
            let flags =
                SINGLE | if n.is_some() { HAS_NORMALS } else { 0 } | if uvs.is_some() { HAS_TEXCOORDS } else { 0 };
            raw.extend(flags.to_le_bytes());
            raw.extend(b"shape\0");
            raw.extend((p.len() as u64).to_le_bytes());
            raw.extend((t.len() as u64).to_le_bytes());
            for v in p.iter().chain(n.iter().flatten()) {
                for c in v.to_array() {
                    raw.extend(c.to_le_bytes());
                }
            }
            for c in uvs.iter().flat_map(|t| t.iter()).flat_map(|t| t.to_array()) {
                raw.extend(c.to_le_bytes());
            }
            for i in t.iter().flatten() {
                raw.extend(i.to_le_bytes());
            }
            let mut z = ZlibEncoder::new(Vec::new(), flate2::Compression::default());
            z.write_all(&raw).unwrap();
            out.extend(z.finish().unwrap());
        }
        for o in &offsets {
            out.extend(o.to_le_bytes());
        }
        out.extend((offsets.len() as u32).to_le_bytes());
        out
    }

    fn triangle(z: f32) -> Shape {
        (vec![Vec3::new(0.0, 0.0, z), Vec3::X, Vec3::Y], Some(vec![Vec3::Z; 3]), vec![[0, 1, 2]])
    }

    #[test]
    fn shapes_are_found_through_the_table() {
        let file = write(&[triangle(0.0), triangle(5.0)]);
        let m = parse(&file, 1).unwrap();
        assert_eq!(m.positions[0].z, 5.0);
        assert_eq!(m.indices, vec![[0, 1, 2]]);
        assert_eq!(m.normals.unwrap(), vec![Vec3::Z; 3]);
        assert!(parse(&file, 2).unwrap_err().contains("out of range"));
    }

    #[test]
    fn texture_coordinates_are_stored_as_written() {
        let uvs = [Vec2::new(0.0, 0.25), Vec2::new(1.0, 0.5), Vec2::new(0.5, 1.0)];
        let m = parse(&write_with_uvs(&[triangle(0.0)], Some(&uvs)), 0).unwrap();
        assert_eq!(m.uvs.unwrap(), uvs.to_vec());
        assert_eq!(m.normals.unwrap(), vec![Vec3::Z; 3]);
        assert!(parse(&write(&[triangle(0.0)]), 0).unwrap().uvs.is_none());
    }

    #[test]
    fn corrupt_files_are_errors() {
        let file = write(&[triangle(0.0)]);
        assert!(parse(b"not a mesh at all", 0).unwrap_err().contains("magic"));
        let mut cut = file.clone();
        cut.drain(20..30);
        assert!(parse(&cut, 0).is_err());
        let mut bad = write(&[(vec![Vec3::ZERO, Vec3::X, Vec3::Y], None, vec![[0, 1, 7]])]);
        assert!(parse(&bad, 0).unwrap_err().contains("vertex 7"));
        let n = bad.len();
        bad[n - 4] = 200;
        assert!(parse(&bad, 0).is_err());
    }
}
