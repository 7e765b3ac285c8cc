//! Stanford PLY meshes (ASCII and binary of either byte order), as Mitsuba 3's `ply` reads them: vertex
//! positions, optional normals (`nx`, `ny`, `nz`) and texture coordinates (`u`/`v`, else
//! `texture_u`/`texture_v`, else `s`/`t`, in Mitsuba's order of preference; `v` replaced by `1 - v` with
//! `flip_tex_coords`, false by default for PLY), and polygonal faces (`vertex_indices` or `vertex_index`),
//! split into triangle fans. Other elements and properties are skipped.

use crate::geometry::TriangleMesh;
use glam::{Vec2, Vec3};
use std::path::Path;

/// A scalar type of the format.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Scalar {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::F64 => 8,
        }
    }
}

/// One property of an element: a scalar, or a list with its count type.
#[derive(Clone, Debug)]
struct Property {
    name: String,
    ty: Scalar,
    list_count: Option<Scalar>,
}

/// An element of the header: its name, its number of rows and the properties of each row.
#[derive(Clone, Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Property>,
}

impl Element {
    /// The column of the first property named one of `names`.
    fn column(&self, names: &[&str]) -> Option<usize> {
        self.props.iter().position(|p| names.contains(&p.name.as_str()))
    }

    /// The columns of the properties `names`, when all are present.
    fn columns<const N: usize>(&self, names: [&str; N]) -> Option<[usize; N]> {
        let mut out = [0; N];
        for (o, name) in out.iter_mut().zip(names) {
            *o = self.column(&[name])?;
        }
        Some(out)
    }
}

/// How the body is written.
#[derive(Clone, Copy, PartialEq)]
enum Format {
    Ascii,
    Little,
    Big,
}

impl Format {
    /// The format of a `format` line.
    fn parse(name: &str) -> Result<Self, String> {
        match name {
            "ascii" => Ok(Format::Ascii),
            "binary_little_endian" => Ok(Format::Little),
            "binary_big_endian" => Ok(Format::Big),
            other => Err(format!("unknown format \"{other}\"")),
        }
    }
}

/// Where the values of an element's rows come from.
struct Reader<'a> {
    format: Format,
    bytes: &'a [u8],
    pos: usize,
    tokens: std::str::SplitAsciiWhitespace<'a>,
}

impl<'a> Reader<'a> {
    /// The reader of the body of `bytes`, which starts at `body`.
    fn new(format: Format, bytes: &'a [u8], body: usize) -> Result<Self, String> {
        let text = if format == Format::Ascii {
            std::str::from_utf8(&bytes[body..]).map_err(|_| "the ASCII body is not text")?
        } else {
            ""
        };
        Ok(Self { format, bytes, pos: body, tokens: text.split_ascii_whitespace() })
    }

    /// Reads every row of `e`: each list goes to `list(column, values)` as soon as it is read, then the
    /// row's scalars to `row` (indexed by column; a list's column holds 0).
    fn rows(
        &mut self,
        e: &Element,
        mut list: impl FnMut(usize, Vec<f64>) -> Result<(), String>,
        mut row: impl FnMut(&[f64]),
    ) -> Result<(), String> {
        let mut scalars = vec![0.0f64; e.props.len()];
        for _ in 0..e.count {
            for (i, p) in e.props.iter().enumerate() {
                match p.list_count {
                    None => scalars[i] = self.value(p.ty)?,
                    Some(c) => {
                        let n = self.value(c)?;
                        if !(0.0..=1e6).contains(&n) || n.fract() != 0.0 {
                            return Err(format!("bad list length {n}"));
                        }
                        let mut values = Vec::with_capacity(n as usize);
                        for _ in 0..n as usize {
                            values.push(self.value(p.ty)?);
                        }
                        list(i, values)?;
                    }
                }
            }
            row(&scalars);
        }
        Ok(())
    }

    /// The next value, of type `ty`.
    fn value(&mut self, ty: Scalar) -> Result<f64, String> {
        if self.format == Format::Ascii {
            let t = self.tokens.next().ok_or("the file ends before its elements do")?;
            return t.parse::<f64>().map_err(|_| format!("expected a number, found \"{t}\""));
        }
        let n = ty.size();
        let raw = self.bytes.get(self.pos..self.pos + n).ok_or("the file ends before its elements do")?;
        self.pos += n;
        let mut b = [0u8; 8];
        b[..n].copy_from_slice(raw);
        if self.format == Format::Big {
            b[..n].reverse();
        }
        Ok(match ty {
            Scalar::I8 => b[0] as i8 as f64,
            Scalar::U8 => b[0] as f64,
            Scalar::I16 => i16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::U16 => u16::from_le_bytes([b[0], b[1]]) as f64,
            Scalar::I32 => i32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
            Scalar::F64 => f64::from_le_bytes(b),
        })
    }
}

/// Reads a PLY file in object space; normals as stored (if any), texture coordinates flipped vertically
/// with `flip_tex_coords`.
pub(crate) fn read_ply(path: &Path, flip_tex_coords: bool) -> Result<TriangleMesh, String> {
    let name = path.display();
    let bytes = std::fs::read(path).map_err(|e| format!("cannot read mesh file \"{name}\": {e}"))?;
    let mut mesh = parse(&bytes).map_err(|m| format!("PLY file \"{name}\": {m}"))?;
    if flip_tex_coords {
        mesh.uvs.iter_mut().flatten().for_each(|t| t.y = 1.0 - t.y);
    }
    Ok(mesh)
}

/// The largest element count accepted (a guard against absurd headers before allocating).
const MAX_COUNT: usize = 1 << 31;

/// What the elements hold, gathered in file order.
#[derive(Default)]
struct Parts {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    uvs: Vec<Vec2>,
    /// Each face's vertex indices, as stored (any number of them).
    faces: Vec<Vec<u32>>,
}

fn parse(bytes: &[u8]) -> Result<TriangleMesh, String> {
    let (header, body) = split_header(bytes)?;
    let (format, elements) = parse_header(header)?;
    let mut r = Reader::new(format, bytes, body)?;
    let mut parts = Parts::default();
    for e in &elements {
        match e.name.as_str() {
            "vertex" => read_vertices(&mut r, e, &mut parts)?,
            "face" => read_faces(&mut r, e, &mut parts.faces)?,
            _ => r.rows(e, |_, _| Ok(()), |_| {})?,
        }
    }
    triangulate(parts)
}

/// The header's text (before `end_header`) and where the body starts, past the header's line end
/// ("\n" or "\r\n").
fn split_header(bytes: &[u8]) -> Result<(&str, usize), String> {
    let end = find(bytes, b"end_header").ok_or("not a PLY file (no end_header)")?;
    let header = std::str::from_utf8(&bytes[..end]).map_err(|_| "the header is not text")?;
    let mut body = end + b"end_header".len();
    if bytes.get(body) == Some(&b'\r') {
        body += 1;
    }
    if bytes.get(body) == Some(&b'\n') {
        body += 1;
    }
    Ok((header, body))
}

/// The body's format and the elements the header declares, in order.
fn parse_header(header: &str) -> Result<(Format, Vec<Element>), String> {
    let mut lines = header.lines();
    if lines.next().map(str::trim) != Some("ply") {
        return Err("not a PLY file (it does not start with \"ply\")".into());
    }
    let mut format = None;
    let mut elements: Vec<Element> = Vec::new();
    for line in lines {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            [] | ["comment", ..] | ["obj_info", ..] => {}
            ["format", f, _version] => format = Some(Format::parse(f)?),
            ["element", n, count] => {
                let count: usize = count.parse().map_err(|_| format!("bad element count \"{count}\""))?;
                if count > MAX_COUNT {
                    return Err(format!("element \"{n}\" has {count} rows, more than {MAX_COUNT}"));
                }
                elements.push(Element { name: n.to_string(), count, props: Vec::new() });
            }
            ["property", "list", c, t, n] => {
                let (Some(c), Some(t)) = (Scalar::parse(c), Scalar::parse(t)) else {
                    return Err(format!("unknown property type in \"{line}\""));
                };
                let e = elements.last_mut().ok_or("a property before any element")?;
                e.props.push(Property { name: n.to_string(), ty: t, list_count: Some(c) });
            }
            ["property", t, n] => {
                let t = Scalar::parse(t).ok_or_else(|| format!("unknown property type in \"{line}\""))?;
                let e = elements.last_mut().ok_or("a property before any element")?;
                e.props.push(Property { name: n.to_string(), ty: t, list_count: None });
            }
            _ => return Err(format!("unexpected header line \"{line}\"")),
        }
    }
    let format = format.ok_or("the header has no format line")?;
    Ok((format, elements))
}

/// The rows of the vertex element: positions, and normals and texture coordinates where it has them.
fn read_vertices(r: &mut Reader, e: &Element, parts: &mut Parts) -> Result<(), String> {
    let xyz = e.columns(["x", "y", "z"]).ok_or("the vertex element lacks x, y or z")?;
    let nxyz = e.columns(["nx", "ny", "nz"]);
    let uv = [["u", "v"], ["texture_u", "texture_v"], ["s", "t"]].into_iter().find_map(|names| e.columns(names));
    r.rows(
        e,
        |_, _| Ok(()),
        |row| {
            let v = |k: [usize; 3]| Vec3::new(row[k[0]] as f32, row[k[1]] as f32, row[k[2]] as f32);
            parts.positions.push(v(xyz));
            if let Some(nxyz) = nxyz {
                parts.normals.push(v(nxyz));
            }
            if let Some([u, v]) = uv {
                parts.uvs.push(Vec2::new(row[u] as f32, row[v] as f32));
            }
        },
    )
}

/// The rows of the face element: each face's vertex indices.
fn read_faces(r: &mut Reader, e: &Element, faces: &mut Vec<Vec<u32>>) -> Result<(), String> {
    let indices = e.column(&["vertex_indices", "vertex_index"]).ok_or("the face element lacks vertex_indices")?;
    let list = |column: usize, values: Vec<f64>| {
        if column == indices {
            faces.push(vertex_indices(&values)?);
        }
        Ok(())
    };
    r.rows(e, list, |_| {})
}

/// A face's list as vertex indices: whole numbers from 0 to `u32::MAX`.
fn vertex_indices(list: &[f64]) -> Result<Vec<u32>, String> {
    list.iter()
        .map(|&v| {
            if v < 0.0 || v.fract() != 0.0 || v > u32::MAX as f64 {
                return Err(format!("face refers to vertex {v}"));
            }
            Ok(v as u32)
        })
        .collect()
}

/// The mesh of what was read: every face checked against the vertices and split into a triangle fan.
fn triangulate(parts: Parts) -> Result<TriangleMesh, String> {
    let Parts { positions, normals, uvs, faces } = parts;
    let n = positions.len() as u32;
    let mut indices = Vec::new();
    for f in &faces {
        if f.len() < 3 {
            return Err(format!("a face needs at least three vertices, found {}", f.len()));
        }
        if let Some(&bad) = f.iter().find(|&&i| i >= n) {
            return Err(format!("face refers to vertex {bad}, but only {n} are defined"));
        }
        for k in 1..f.len() - 1 {
            indices.push([f[0], f[k], f[k + 1]]);
        }
    }
    if indices.is_empty() {
        return Err("the mesh has no faces".into());
    }
    Ok(TriangleMesh {
        positions,
        indices,
        normals: (!normals.is_empty()).then_some(normals),
        uvs: (!uvs.is_empty()).then_some(uvs),
    })
}

fn find(hay: &[u8], needle: &[u8]) -> Option<usize> {
    hay.windows(needle.len()).take(1 << 16).position(|w| w == needle)
}

#[cfg(test)]
mod tests {
    use super::parse;

    const QUAD: &str = "ply\nformat ascii 1.0\ncomment a unit square\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 0 0 1 0 0\n1 0 0 0 0 1 1 0\n1 1 0 0 0 1 1 1\n0 1 0 0 0 1 0 1\n4 0 1 2 3\n";

    #[test]
    fn texture_coordinates_come_from_u_and_v() {
        let m = parse(QUAD.as_bytes()).unwrap();
        let want = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)].map(|(u, v)| glam::Vec2::new(u, v));
        assert_eq!(m.uvs.unwrap(), want.to_vec());
        let st = QUAD
            .replace("property float u\n", "property float s\n")
            .replace("property float v\n", "property float t\n");
        assert_eq!(parse(st.as_bytes()).unwrap().uvs.unwrap(), want.to_vec());
        let none = QUAD.replace("property float v\n", "property float w\n");
        assert!(parse(none.as_bytes()).unwrap().uvs.is_none(), "u without v is no texture coordinate");
    }

    #[test]
    fn ascii_polygons_become_triangle_fans() {
        let m = parse(QUAD.as_bytes()).unwrap();
        assert_eq!(m.positions.len(), 4);
        assert_eq!(m.indices, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(m.normals.unwrap()[2], glam::Vec3::Z);
    }

    #[test]
    fn binary_files_of_both_byte_orders_read_alike() {
        for (fmt, big) in [("binary_little_endian", false), ("binary_big_endian", true)] {
            let mut b = format!("ply\nformat {fmt} 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar uint vertex_indices\nend_header\n").into_bytes();
            for v in [0.0f32, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0, 0.0] {
                b.extend(if big { v.to_be_bytes() } else { v.to_le_bytes() });
            }
            b.push(3);
            for i in [0u32, 1, 2] {
                b.extend(if big { i.to_be_bytes() } else { i.to_le_bytes() });
            }
            let m = parse(&b).unwrap();
            assert_eq!(m.positions[2], glam::Vec3::new(0.0, 2.0, 0.0), "{fmt}");
            assert_eq!(m.indices, vec![[0, 1, 2]]);
            assert!(m.normals.is_none());
        }
    }

    #[test]
    fn bad_files_are_errors() {
        let truncated = &QUAD[..QUAD.len() - 6];
        for (text, want) in [
            ("solid\n", "not a PLY file"),
            (truncated, "ends before"),
            (&QUAD.replace("4 0 1 2 3", "4 0 1 2 9"), "refers to vertex 9"),
            (&QUAD.replace("4 0 1 2 3", "2 0 1"), "at least three"),
            (&QUAD.replace("format ascii", "format weird"), "unknown format"),
        ] {
            let e = parse(text.as_bytes()).unwrap_err();
            assert!(e.contains(want), "{e}");
        }
    }
}
