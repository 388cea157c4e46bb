//! `mesh`, `mesh2` and `height_field` blocks.
//!
//! A mesh's triangles (and a mesh2's lists) come first, then its modifiers. The lists
//! of a mesh2 are read in POV-Ray's order, each checked as it arrives: counts against
//! the entries that follow, indices against the lists they index, normals for length;
//! every error points at the entry and names its index. Lists written as plain numbers
//! are read here from the source text, where the parser left them
//! ([`NumberList`](crate::syntax::ast::NumberList)); any other list is evaluated item by
//! item (so `#for` loops and expressions work) into the same entries.
//!
//! A mesh whose triangles carry textures of their own becomes a union of one mesh part
//! per texture, all sharing the same triangle data (see `geometry::mesh`).

use std::rc::Rc;
use std::sync::Arc;

use glam::{DAffine3, DVec2, DVec3};

use super::context::misplaced;
use super::value::Value;
use super::{EvalResult, Evaluator, Sink, error};
use crate::diag::{Diagnostic, FileId, Span};
use crate::geometry::Shape;
use crate::geometry::height_field::HeightField;
use crate::geometry::mesh::{FLAT, Mesh, MeshData, MeshTriangle, MeshUvs};
use crate::geometry::smooth_triangle::SmoothTriangle;
use crate::geometry::triangle::Triangle;
use crate::scene::graph::{ObjectKind, ObjectNode, Primitive, Texture};
use crate::syntax::ast::{Block, Item, ItemKind, ListElem, Setting};
use crate::syntax::keywords::Kw;
use crate::syntax::read_number_list;

impl Evaluator<'_> {
    /// `mesh { }`, `mesh2 { }` or `height_field { }`.
    pub(crate) fn mesh_object(&mut self, b: &Block) -> EvalResult<ObjectNode> {
        if b.kw == Kw::HeightField {
            let mut body = HfBody { block: b, source: None, smooth: false, water_level: 0.0, node: None };
            self.run(&b.items, &mut body)?;
            return body.finish(self);
        }
        let mut body = MeshBody::new(b);
        self.run(&b.items, &mut body)?;
        body.finish(self)
    }
}

/// Marks a triangle's texture key that indexes `MeshBody::corner_sets`.
const CORNERS: u32 = 1 << 31;

/// Whether `t` reads surface coordinates anywhere.
fn uses_uv(t: &Texture) -> bool {
    t.uv_mapped
        || t.pigment.uv_mapped
        || t.normal.as_ref().is_some_and(|n| n.uv_mapped)
        || t.under.as_deref().is_some_and(uses_uv)
}

/// What a mesh or mesh2 body has read so far.
struct MeshBody<'b> {
    block: &'b Block,
    vertices: Vec<DVec3>,
    normals: Vec<DVec3>,
    triangles: Vec<MeshTriangle>,
    /// Per-triangle textures (a mesh's) or the texture list (a mesh2's).
    textures: Vec<Rc<Texture>>,
    /// mesh2: the texture indices of faces that blend three, one entry per distinct
    /// three (see [`CORNERS`]).
    corner_sets: Vec<[u32; 3]>,
    inside_vector: Option<DVec3>,
    /// mesh2: which lists have been read, in order, and their sizes.
    read: Vec<Kw>,
    /// `uv_vectors` (mesh2, or an imported model's texture coordinates), or each mesh
    /// triangle's three.
    uvs: Vec<DVec2>,
    /// The indices into `uvs` of each triangle's corners, parallel to `triangles`; empty
    /// when the mesh has no surface coordinates.
    uv_corners: Vec<[u32; 3]>,
    /// mesh2: the face list's entries, until the normal indices (if any) are known.
    faces: Vec<Face>,
    degenerate: usize,
    node: Option<ObjectNode>,
}

/// A mesh2 face as read: vertex indices, texture, where it is written.
#[derive(Clone, Copy)]
struct Face {
    v: [u32; 3],
    n: [u32; 3],
    /// Indices into the uv list; the vertex indices until `uv_indices` says otherwise.
    uv: [u32; 3],
    texture: u32,
    span: Span,
}

impl<'b> MeshBody<'b> {
    fn new(block: &'b Block) -> MeshBody<'b> {
        MeshBody {
            block,
            vertices: Vec::new(),
            normals: Vec::new(),
            triangles: Vec::new(),
            textures: Vec::new(),
            corner_sets: Vec::new(),
            inside_vector: None,
            read: Vec::new(),
            uvs: Vec::new(),
            uv_corners: Vec::new(),
            faces: Vec::new(),
            degenerate: 0,
            node: None,
        }
    }

    fn kw(&self) -> Kw {
        self.block.kw
    }

    /// Builds the object once its triangles are all read.
    fn node(&mut self, ev: &mut Evaluator<'_>) -> EvalResult<&mut ObjectNode> {
        if self.node.is_none() {
            let node = self.build(ev)?;
            self.node = Some(node);
        }
        Ok(self.node.as_mut().expect("built above"))
    }

    fn build(&mut self, ev: &mut Evaluator<'_>) -> EvalResult<ObjectNode> {
        let b = self.block;
        if self.kw() == Kw::Mesh2 {
            self.mesh2_triangles(ev)?;
        }
        if self.degenerate > 0 {
            let n = self.degenerate;
            ev.warn(
                Diagnostic::warning(
                    "rayscene::degenerate",
                    format!("this {} has {n} degenerate triangle{}", b.kw.text(), if n == 1 { "" } else { "s" }),
                    b.keyword,
                )
                .with_label("dropped")
                .with_help("a triangle whose corners lie on one line (or coincide) has no surface; remove it"),
            );
        }
        if self.triangles.is_empty() {
            return error(format!("this {} has no triangles", b.kw.text()), b.keyword, "empty").map_err(|e| {
                e.with_help(if b.kw == Kw::Mesh {
                    "write `triangle { }` or `smooth_triangle { }` blocks inside it"
                } else {
                    "give it `vertex_vectors { }` and `face_indices { }`"
                })
            });
        }
        let uvs = (!self.uv_corners.is_empty())
            .then(|| MeshUvs { coords: std::mem::take(&mut self.uvs), corners: std::mem::take(&mut self.uv_corners) });
        let data = MeshData::with_uvs(
            std::mem::take(&mut self.vertices),
            std::mem::take(&mut self.normals),
            std::mem::take(&mut self.triangles),
            self.inside_vector,
            uvs,
        )
        .expect("the triangles are not empty");
        let data = Arc::new(data);
        let prim =
            |m: Mesh| ObjectKind::Primitive(Primitive { shape: Shape::Mesh(Arc::new(m)), base: DAffine3::IDENTITY });
        let mut used: Vec<u32> = data.triangles.iter().map(|t| t.texture).collect();
        used.sort_unstable();
        used.dedup();
        if used == [FLAT] {
            return Ok(ObjectNode::new(prim(Mesh::whole(data)), b.span));
        }
        // One part per texture; the part without one takes the mesh's.
        let mut children = Vec::with_capacity(used.len());
        for tex in used {
            let tris: Vec<u32> =
                (0..data.triangles.len() as u32).filter(|&i| data.triangles[i as usize].texture == tex).collect();
            let child = if tex == FLAT {
                ObjectNode::new(prim(Mesh::part(data.clone(), tris)), b.span)
            } else if tex & CORNERS != 0 {
                // The blend is the material's; the part's hits carry the weights.
                let mut child = ObjectNode::new(prim(Mesh::corner_blended_part(data.clone(), tris)), b.span);
                let set = self.corner_sets[(tex & !CORNERS) as usize];
                let extra = child.extra.get_or_insert_with(Default::default);
                extra.part_textures = set.iter().map(|&t| Some(self.textures[t as usize].clone())).collect();
                child
            } else {
                let mut child = ObjectNode::new(prim(Mesh::part(data.clone(), tris)), b.span);
                ev.attach_texture(&mut child, (*self.textures[tex as usize]).clone());
                child
            };
            children.push(child);
        }
        Ok(ObjectNode::new(ObjectKind::Union(children.into()), b.span))
    }

    fn finish(mut self, ev: &mut Evaluator<'_>) -> EvalResult<ObjectNode> {
        self.node(ev)?;
        Ok(self.node.take().expect("built above"))
    }

    /// Refuses mesh contents after the first modifier.
    fn before_modifiers(&self, item: &Item, what: &str) -> EvalResult<()> {
        if self.node.is_some() {
            return error(
                format!("{what} must come before the {}'s modifiers", self.kw().text()),
                item.span,
                "too late",
            )
            .map_err(|e| e.with_help("write the triangles and lists first, then transforms and textures"));
        }
        Ok(())
    }

    /// `triangle { }` or `smooth_triangle { }` in a mesh; a degenerate one is dropped.
    fn triangle(&mut self, ev: &mut Evaluator<'_>, b: &Block) -> EvalResult<()> {
        let mut sink = TriangleBody { values: Vec::new(), texture: None, uv: None };
        ev.run(&b.items, &mut sink)?;
        let args = ev.positional(b.kw, &sink.values, b.keyword.after())?;
        let texture = match sink.texture {
            None => FLAT,
            Some(t) => match self.textures.iter().position(|u| **u == t) {
                Some(i) => i as u32,
                None => {
                    self.textures.push(Rc::new(t));
                    (self.textures.len() - 1) as u32
                }
            },
        };
        let base = self.vertices.len() as u32;
        let v = [base, base + 1, base + 2];
        if b.kw == Kw::Triangle {
            let Ok(t) = Triangle::new(args.vec3(0), args.vec3(1), args.vec3(2)) else {
                self.degenerate += 1;
                return Ok(());
            };
            self.vertices.extend(t.corners);
            self.triangles.push(MeshTriangle { v, n: [FLAT; 3], texture });
        } else {
            let (p, n) = (|i: usize| args.vec3(2 * i), |i: usize| args.vec3(2 * i + 1));
            let Ok(t) = SmoothTriangle::new(p(0), n(0), p(1), n(1), p(2), n(2)) else {
                self.degenerate += 1;
                return Ok(());
            };
            let nb = self.normals.len() as u32;
            self.vertices.extend(t.corners);
            self.normals.extend(t.normals);
            self.triangles.push(MeshTriangle { v, n: [nb, nb + 1, nb + 2], texture });
        }
        self.push_triangle_uvs(sink.uv);
        Ok(())
    }

    /// The corner coordinates of the mesh triangle just added: once one triangle has
    /// `uv_vectors`, every triangle has coordinates, zero where none are written.
    fn push_triangle_uvs(&mut self, uv: Option<[DVec2; 3]>) {
        if uv.is_none() && self.uv_corners.is_empty() {
            return;
        }
        // The triangles before the first with coordinates get zeros, then this one its own.
        while self.uv_corners.len() + 1 < self.triangles.len() {
            self.push_uv_corners([DVec2::ZERO; 3]);
        }
        self.push_uv_corners(uv.unwrap_or([DVec2::ZERO; 3]));
    }

    fn push_uv_corners(&mut self, corners: [DVec2; 3]) {
        let base = self.uvs.len() as u32;
        self.uvs.extend(corners);
        self.uv_corners.push([base, base + 1, base + 2]);
    }

    /// One mesh2 list, evaluated or pre-read.
    fn list(
        &mut self,
        ev: &mut Evaluator<'_>,
        kw: Kw,
        keyword: Span,
        span: Span,
        elems: &[ListElem],
    ) -> EvalResult<()> {
        const ORDER: [Kw; 7] = [
            Kw::VertexVectors,
            Kw::NormalVectors,
            Kw::UvVectors,
            Kw::TextureList,
            Kw::FaceIndices,
            Kw::NormalIndices,
            Kw::UvIndices,
        ];
        let rank = |k: Kw| ORDER.iter().position(|o| *o == k).unwrap_or(0);
        if let Some(&last) = self.read.last()
            && rank(last) >= rank(kw)
        {
            return error(
                format!("`{}` must come before `{}` in a mesh2", kw.text(), last.text()),
                keyword,
                "out of order",
            )
            .map_err(|e| {
                e.with_help(
                    "the lists go in this order: vertex_vectors, normal_vectors, uv_vectors, texture_list, \
                     face_indices, normal_indices, uv_indices, each at most once",
                )
            });
        }
        if kw == Kw::FaceIndices && !self.read.contains(&Kw::VertexVectors) {
            return error("`face_indices` needs `vertex_vectors` before it", keyword, "no vertices yet")
                .map_err(|e| e.with_help("list the vertices first: `vertex_vectors { n, <x, y, z>, ... }`"));
        }
        if kw == Kw::NormalIndices && !self.read.contains(&Kw::NormalVectors) {
            return error("`normal_indices` needs `normal_vectors` before it", keyword, "no normals")
                .map_err(|e| e.with_help("list the normals first: `normal_vectors { n, <x, y, z>, ... }`"));
        }
        self.read.push(kw);
        let count = list_count(kw, keyword, span, elems)?;
        let entries = &elems[1..];
        match kw {
            Kw::VertexVectors | Kw::NormalVectors | Kw::UvVectors => {
                let file = keyword.file;
                expect_entries(kw, file, entries, count)?;
                match kw {
                    Kw::VertexVectors => self.vertices = entries.iter().map(|e| DVec3::from_array(e.v)).collect(),
                    Kw::NormalVectors => {
                        let mut normals = Vec::with_capacity(entries.len());
                        for (i, e) in entries.iter().enumerate() {
                            let Some(n) = DVec3::from_array(e.v).try_normalize() else {
                                return error(
                                    format!("normal {i} of this mesh2 is the zero vector"),
                                    elem_span(file, e),
                                    format!("normal_vectors entry {i}"),
                                )
                                .map_err(|e| e.with_help("a normal needs a direction; give it a non-zero length"));
                            };
                            normals.push(n);
                        }
                        self.normals = normals;
                    }
                    _ => self.uvs = entries.iter().map(|e| DVec2::new(e.v[0], e.v[1])).collect(),
                }
            }
            Kw::FaceIndices => self.face_list(ev, keyword, count, entries)?,
            Kw::NormalIndices | Kw::UvIndices => {
                let file = keyword.file;
                expect_entries(kw, file, entries, count)?;
                if count != self.faces.len() {
                    return error(
                        format!("this `{}` has {count} entries, but face_indices has {}", kw.text(), self.faces.len()),
                        elem_span(file, &elems[0]),
                        "one per face",
                    );
                }
                let (limit, of) = if kw == Kw::NormalIndices {
                    (self.normals.len(), "normal_vectors")
                } else {
                    (self.uvs.len(), "uv_vectors")
                };
                for (i, e) in entries.iter().enumerate() {
                    let ix = indices(kw, i, e, limit, of, file)?;
                    if kw == Kw::NormalIndices {
                        self.faces[i].n = ix;
                    } else {
                        self.faces[i].uv = ix;
                    }
                }
            }
            // Its textures are read by the caller.
            _ => {}
        }
        Ok(())
    }

    /// `face_indices { n, <a, b, c> [, t | , t1, t2, t3], ... }`.
    fn face_list(
        &mut self,
        _ev: &mut Evaluator<'_>,
        keyword: Span,
        count: usize,
        entries: &[ListElem],
    ) -> EvalResult<()> {
        let file = keyword.file;
        let mut faces = Vec::with_capacity(count);
        let mut k = 0;
        while k < entries.len() {
            let e = &entries[k];
            let i = faces.len();
            if e.len == 0 {
                return error(
                    format!("face {i} of this mesh2 should start with its vertex indices `<a, b, c>`"),
                    elem_span(file, e),
                    "expected `<a, b, c>`",
                )
                .map_err(|e| e.with_help("after a face's `<a, b, c>` come one texture index, three, or none"));
            }
            if e.len != 3 {
                return error(
                    format!("face {i} of this mesh2 has {} vertex indices, but a face has 3", e.len),
                    elem_span(file, e),
                    "expected `<a, b, c>`",
                );
            }
            let v = indices(Kw::FaceIndices, i, e, self.vertices.len(), "vertex_vectors", file)?;
            k += 1;
            // Then one texture index, or three (one per corner).
            let scalars = entries[k..].iter().take(3).take_while(|e| e.len == 0).count();
            if scalars == 2 {
                return error(
                    format!("face {i} of this mesh2 has 2 texture indices; a face has one or three"),
                    elem_span(file, &entries[k]),
                    "expected one or three",
                );
            }
            let mut corner_textures = [FLAT; 3];
            for (c, t) in entries[k..k + scalars].iter().enumerate() {
                corner_textures[c] = self.texture_index(i, t, file)?;
            }
            if scalars == 1 {
                corner_textures = [corner_textures[0]; 3];
            }
            let texture = self.face_texture(corner_textures, i, entries.get(k), file)?;
            let end = if scalars > 0 { entries[k + scalars - 1].end } else { e.end };
            let span = Span::new(file, e.start as usize, end as usize);
            k += scalars;
            faces.push(Face { v, n: [FLAT; 3], uv: v, texture, span });
        }
        if faces.len() != count {
            return error(
                format!("this face_indices says it has {count} faces, but {} follow", faces.len()),
                keyword,
                "the count does not match",
            )
            .map_err(|e| e.with_help("the first value of a mesh2 list is the number of entries after it"));
        }
        self.faces = faces;
        Ok(())
    }

    /// Turns the mesh2's faces into triangles: normals from `normal_indices`, or from
    /// the vertex indices when there are as many normals as vertices and no indices.
    /// Whether a list of `count` entries (normals or uv vectors) is indexed by the faces'
    /// vertex indices, having no `indices` list of its own: then it needs an entry per
    /// vertex.
    fn indexed_by_vertex(&self, count: usize, indices: Kw, what: &str) -> EvalResult<bool> {
        let by_vertex = count > 0 && !self.read.contains(&indices);
        if by_vertex && count < self.vertices.len() {
            let list = indices.text();
            return error(
                format!("this mesh2 has {count} {what} but {} vertices, and no {list}", self.vertices.len()),
                self.block.keyword,
                format!("{what} without indices"),
            )
            .map_err(|e| e.with_help(&format!("add `{list} {{ }}`, or give one entry of {what} per vertex")));
        }
        Ok(by_vertex)
    }

    /// A face's texture index `t`, checked against the texture list.
    fn texture_index(&self, face: usize, t: &ListElem, file: FileId) -> EvalResult<u32> {
        let n = self.textures.len();
        let idx = t.v[0];
        if idx.fract() != 0.0 || idx < 0.0 || idx >= n as f64 {
            let list = if n == 0 {
                "there is no texture_list".to_string()
            } else {
                format!("texture_list has {n} (0 to {})", n - 1)
            };
            return error(
                format!("face {face} of this mesh2 has texture index {idx}, out of range: {list}"),
                elem_span(file, t),
                "texture index out of range",
            );
        }
        Ok(idx as u32)
    }

    /// The texture key of a face with textures `corners` (all `FLAT` for none, all one
    /// for one): a texture index, or [`CORNERS`] and an index into `corner_sets` for a
    /// face that blends three.
    fn face_texture(
        &mut self,
        corners: [u32; 3],
        face: usize,
        first: Option<&ListElem>,
        file: FileId,
    ) -> EvalResult<u32> {
        if corners[0] == corners[1] && corners[1] == corners[2] {
            return Ok(corners[0]);
        }
        if let Some(&c) = corners.iter().find(|&&c| uses_uv(&self.textures[c as usize])) {
            let span = first.map_or(self.block.keyword, |t| elem_span(file, t));
            return error(
                format!("face {face} of this mesh2 blends three textures, and texture {c} is uv-mapped"),
                span,
                "uv-mapped texture in a blend",
            )
            .map_err(|e| {
                e.with_help(
                    "a face that blends a texture per corner reads its surface coordinates as the \
                     corners' weights; give it one texture index, or textures without `uv_mapping`",
                )
            });
        }
        let set = match self.corner_sets.iter().position(|s| *s == corners) {
            Some(i) => i,
            None => {
                self.corner_sets.push(corners);
                self.corner_sets.len() - 1
            }
        };
        Ok(CORNERS | set as u32)
    }

    fn mesh2_triangles(&mut self, _ev: &mut Evaluator<'_>) -> EvalResult<()> {
        let b = self.block;
        if !self.read.contains(&Kw::FaceIndices) {
            return error("this mesh2 has no `face_indices`", b.keyword, "no faces")
                .map_err(|e| e.with_help("give it `vertex_vectors { }` and `face_indices { }`"));
        }
        let by_vertex = self.indexed_by_vertex(self.normals.len(), Kw::NormalIndices, "normals")?;
        self.indexed_by_vertex(self.uvs.len(), Kw::UvIndices, "uv_vectors")?;
        let mut triangles = Vec::with_capacity(self.faces.len());
        let mut uv_corners = Vec::new();
        for f in &self.faces {
            let corners = f.v.map(|i| self.vertices[i as usize]);
            if crate::geometry::triangle::Triangle::new(corners[0], corners[1], corners[2]).is_err() {
                self.degenerate += 1;
                continue;
            }
            let _ = f.span;
            let n = if by_vertex { f.v } else { f.n };
            triangles.push(MeshTriangle { v: f.v, n, texture: f.texture });
            if !self.uvs.is_empty() {
                uv_corners.push(f.uv);
            }
        }
        self.faces = Vec::new();
        self.triangles = triangles;
        self.uv_corners = uv_corners;
        Ok(())
    }

    /// `import "model.obj"` (rayscene's own): the file's vertices, normals and faces
    /// stand for `vertex_vectors`, `normal_vectors` and `face_indices`.
    fn import(&mut self, ev: &mut Evaluator<'_>, s: &Setting) -> EvalResult<()> {
        let e = ev.one_arg(s)?;
        let name = ev.eval_string(e, "a model file name")?;
        if ev.out.dialect == Some(super::Dialect::Pov) {
            ev.warn(
                Diagnostic::warning("rayscene::extension", "`import` is a rayscene extension", s.keyword_span)
                    .with_label("POV-Ray cannot read this")
                    .with_help("to render the scene in POV-Ray, convert the model to `mesh2` lists"),
            );
        }
        if !self.read.is_empty() {
            return error(
                "`import` replaces the mesh2's lists, so it must be the only one",
                s.keyword_span,
                "lists before it",
            )
            .map_err(|e| e.with_help("write either `import \"file.obj\"` or the lists, not both"));
        }
        let Some(path) = super::images::find_file(ev, &name, e.span) else {
            return error(format!("cannot find model file `{name}`"), e.span, "not found").map_err(|e| {
                e.with_help("the file is looked for next to the scene, in the current folder and in `-I` folders")
            });
        };
        let options = tobj::LoadOptions { single_index: true, triangulate: true, ..Default::default() };
        let (models, _materials) = tobj::load_obj(&path, &options).map_err(|err| {
            Diagnostic::error("rayscene::import", format!("cannot read `{name}` as an OBJ model: {err}"), e.span)
                .with_label("here")
                .with_help("`import` reads Wavefront OBJ files")
        })?;
        let with_normals = models.iter().all(|m| !m.mesh.normals.is_empty());
        let with_uvs = models.iter().all(|m| !m.mesh.texcoords.is_empty());
        let (mut vertices, mut normals, mut faces) = (Vec::new(), Vec::new(), Vec::new());
        let mut uvs = Vec::new();
        for m in &models {
            let base = vertices.len() as u32;
            let mesh = &m.mesh;
            vertices.extend(mesh.positions.chunks_exact(3).map(|p| DVec3::new(p[0].into(), p[1].into(), p[2].into())));
            if with_normals {
                for (i, n) in mesh.normals.chunks_exact(3).enumerate() {
                    let Some(n) = DVec3::new(n[0].into(), n[1].into(), n[2].into()).try_normalize() else {
                        return error(
                            format!("normal {} of `{name}` is the zero vector", normals.len() + i),
                            e.span,
                            "a zero normal in this file",
                        );
                    };
                    normals.push(n);
                }
            }
            if with_uvs {
                uvs.extend(mesh.texcoords.chunks_exact(2).map(|t| DVec2::new(t[0].into(), t[1].into())));
            }
            for f in mesh.indices.chunks_exact(3) {
                let v = [f[0] + base, f[1] + base, f[2] + base];
                if let Some(&bad) = v.iter().find(|&&i| i as usize >= vertices.len()) {
                    return error(
                        format!("a face of `{name}` names vertex {bad}, but the file has {}", vertices.len()),
                        e.span,
                        "index out of range in this file",
                    );
                }
                faces.push(Face { v, n: [FLAT; 3], uv: v, texture: FLAT, span: e.span });
            }
        }
        self.vertices = vertices;
        if with_normals && normals.len() == self.vertices.len() {
            self.normals = normals;
        }
        if with_uvs && uvs.len() == self.vertices.len() {
            self.uvs = uvs;
        }
        self.faces = faces;
        self.read = vec![Kw::VertexVectors, Kw::NormalVectors, Kw::UvVectors, Kw::TextureList, Kw::FaceIndices];
        Ok(())
    }

    /// `texture_list { n, texture { }, ... }`.
    fn texture_list(&mut self, ev: &mut Evaluator<'_>, b: &Block) -> EvalResult<()> {
        let mut sink = TextureList { count: None, textures: Vec::new() };
        ev.run(&b.items, &mut sink)?;
        let Some((n, span)) = sink.count else {
            return error("this texture_list does not start with its number of textures", b.keyword, "count missing")
                .map_err(|e| e.with_help("write it as `texture_list { 2, texture { ... } texture { ... } }`"));
        };
        if n != sink.textures.len() as f64 {
            return error(
                format!("this texture_list says it has {n} textures, but {} follow", sink.textures.len()),
                span,
                "the count does not match",
            );
        }
        self.list(
            ev,
            Kw::TextureList,
            b.keyword,
            b.span,
            &[ListElem { v: [n, 0.0, 0.0], len: 0, start: span.start, end: span.end }],
        )?;
        self.textures = sink.textures.into_iter().map(Rc::new).collect();
        Ok(())
    }

    fn setting(&mut self, ev: &mut Evaluator<'_>, s: &Setting, item: &Item) -> EvalResult<bool> {
        match s.kw {
            Kw::InsideVector => {
                self.before_modifiers(item, "`inside_vector`")?;
                let v = ev.setting_vec3(s)?;
                if v == DVec3::ZERO {
                    return error("`inside_vector` is the zero vector", s.args[0].span, "no direction")
                        .map_err(|e| e.with_help("give a direction, such as `inside_vector y`"));
                }
                self.inside_vector = Some(v);
            }
            Kw::Import if self.kw() == Kw::Mesh2 => {
                self.before_modifiers(item, "`import`")?;
                self.import(ev, s)?;
            }
            // The triangles always get a bounding hierarchy; `hierarchy off` changes only
            // the speed in POV-Ray.
            Kw::Hierarchy => {
                ev.flag(s)?;
            }
            _ => return Ok(false),
        }
        Ok(true)
    }
}

/// The count at the start of a list.
fn list_count(kw: Kw, keyword: Span, span: Span, elems: &[ListElem]) -> EvalResult<usize> {
    let Some(first) = elems.first().filter(|e| e.len == 0) else {
        let at = elems.first().map_or(span, |e| elem_span(keyword.file, e));
        return error(format!("this `{}` does not start with its number of entries", kw.text()), at, "count missing")
            .map_err(|e| e.with_help("write the number of entries first: `{ n, ... }`"));
    };
    let n = first.v[0];
    if n.fract() != 0.0 || n < 0.0 || n > u32::MAX as f64 {
        return error(
            format!("the count of this `{}` is {n}", kw.text()),
            elem_span(keyword.file, first),
            "not a count",
        );
    }
    Ok(n as usize)
}

/// Checks that `entries` are `count` vectors (2D or 3D).
fn expect_entries(kw: Kw, file: crate::diag::FileId, entries: &[ListElem], count: usize) -> EvalResult<()> {
    if let Some((i, e)) = entries.iter().enumerate().find(|(_, e)| e.len == 0) {
        return error(
            format!("entry {i} of this `{}` is a number, but the list holds vectors", kw.text()),
            elem_span(file, e),
            "expected `< >`",
        )
        .map_err(|e| e.with_help("the first value of a mesh2 list is the number of entries after it"));
    }
    if entries.len() != count {
        let at = entries.last().map_or(Span::new(file, 0, 0), |e| elem_span(file, e));
        return Err(Diagnostic::error(
            "rayscene::parameters",
            format!("this `{}` says it has {count} entries, but {} follow", kw.text(), entries.len()),
            at,
        )
        .with_label("the last entry")
        .with_help("the first value of a mesh2 list is the number of entries after it")
        .into());
    }
    Ok(())
}

fn elem_span(file: crate::diag::FileId, e: &ListElem) -> Span {
    Span::new(file, e.start as usize, e.end as usize)
}

/// The three indices of entry `i`, each below `limit` (the length of list `of`).
fn indices(kw: Kw, i: usize, e: &ListElem, limit: usize, of: &str, file: crate::diag::FileId) -> EvalResult<[u32; 3]> {
    let mut out = [0u32; 3];
    for (slot, &x) in out.iter_mut().zip(&e.v) {
        if x.fract() != 0.0 || x < 0.0 || x >= limit as f64 {
            let range =
                if limit == 0 { format!("{of} is empty") } else { format!("{of} has {limit} (0 to {})", limit - 1) };
            return error(
                format!("entry {i} of this `{}` has index {x}, out of range: {range}", kw.text()),
                elem_span(file, e),
                format!("index {x} out of range"),
            );
        }
        *slot = x as u32;
    }
    Ok(out)
}

impl Sink for MeshBody<'_> {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let kw = self.kw();
        match &item.kind {
            ItemKind::Block(b) if kw == Kw::Mesh && matches!(b.kw, Kw::Triangle | Kw::SmoothTriangle) => {
                self.before_modifiers(item, "triangles")?;
                self.triangle(ev, b)
            }
            ItemKind::Block(b) if kw == Kw::Mesh2 && b.kw == Kw::TextureList => {
                self.before_modifiers(item, "`texture_list`")?;
                self.texture_list(ev, b)
            }
            ItemKind::Block(b) if kw == Kw::Mesh2 && b.kw.is_mesh2_list() => {
                self.before_modifiers(item, &format!("`{}`", b.kw.text()))?;
                let mut sink = ListBody { elems: Vec::new() };
                ev.run(&b.items, &mut sink)?;
                self.list(ev, b.kw, b.keyword, b.span, &sink.elems)
            }
            ItemKind::NumberList(l) if kw == Kw::Mesh2 => {
                self.before_modifiers(item, &format!("`{}`", l.kw.text()))?;
                let text = &ev.sources.get(l.body.file).text;
                let elems = read_number_list(l, &text[l.body.start as usize..l.body.end as usize]);
                self.list(ev, l.kw, l.keyword, item.span, &elems)
            }
            ItemKind::Setting(s) if self.setting(ev, s, item)? => Ok(()),
            ItemKind::Block(b) if matches!(b.kw, Kw::Triangle | Kw::SmoothTriangle) || b.kw.is_mesh2_list() => {
                misplaced(item, &format!("`{}`", b.kw.text()), &format!("a `{}`", kw.text())).map_err(|e| {
                    e.with_help(if kw == Kw::Mesh {
                        "a mesh holds `triangle` and `smooth_triangle` blocks; lists belong in `mesh2`"
                    } else {
                        "a mesh2 holds lists (`vertex_vectors`, `face_indices`, ...); triangles belong in `mesh`"
                    })
                })
            }
            ItemKind::NumberList(l) => misplaced(item, &format!("`{}`", l.kw.text()), "a `mesh`")
                .map_err(|e| e.with_help("lists such as this belong in `mesh2 { }`")),
            _ => {
                let node = self.node(ev)?;
                ev.object_modifier(node, item)
            }
        }
    }
}

/// The body of a mesh's `triangle { }`: its points, and a texture.
struct TriangleBody {
    values: Vec<(Value, Span)>,
    texture: Option<Texture>,
    /// `uv_vectors <uv1>, <uv2>, <uv3>`: the corners' surface coordinates.
    uv: Option<[DVec2; 3]>,
}

impl Sink for TriangleBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) => {
                let v = ev.eval(e)?;
                self.values.push((v, e.span));
                Ok(())
            }
            ItemKind::Block(b) if b.kw == Kw::Texture => {
                self.texture = Some(ev.texture(b)?);
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::UvVectors => {
                let help = "write `uv_vectors <0, 0>, <1, 0>, <1, 1>` after the points, one `<u, v>` for each corner";
                self.uv = Some(super::patch::uv_points(ev, s, "a mesh triangle", "three", help)?);
                Ok(())
            }
            _ => misplaced(item, &super::context::describe(item), "a mesh's triangle").map_err(|e| {
                e.with_help("a triangle in a mesh takes its points, `uv_vectors` and at most a `texture { }`")
            }),
        }
    }
}

/// A mesh2 list read item by item.
struct ListBody {
    elems: Vec<ListElem>,
}

impl Sink for ListBody {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        let ItemKind::Value(e) = &item.kind else {
            return misplaced(item, &super::context::describe(item), "a mesh2 list")
                .map_err(|e| e.with_help("a list holds its count, then numbers or vectors"));
        };
        let (v, len) = match ev.eval(e)? {
            Value::Float(f) => ([f, 0.0, 0.0], 0),
            Value::Vector(v) if (2..=3).contains(&v.len) => {
                let c = v.components();
                ([c[0], c[1], c.get(2).copied().unwrap_or(0.0)], v.len)
            }
            Value::Poison => return Err(super::Stop::Poisoned),
            other => {
                return error(
                    format!("a mesh2 list holds numbers and vectors, found {}", other.type_name()),
                    e.span,
                    format!("this is {}", other.type_name()),
                );
            }
        };
        super::expr::finite(&v, e.span)?;
        self.elems.push(ListElem { v, len, start: e.span.start, end: e.span.end });
        Ok(())
    }
}

/// `texture_list { n, texture { }, ... }`.
struct TextureList {
    count: Option<(f64, Span)>,
    textures: Vec<Texture>,
}

impl Sink for TextureList {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e) if self.count.is_none() => {
                let n = ev.eval_float(e)?;
                self.count = Some((n, e.span));
                Ok(())
            }
            ItemKind::Block(b) if b.kw == Kw::Texture => {
                self.textures.push(ev.texture(b)?);
                Ok(())
            }
            _ => misplaced(item, &super::context::describe(item), "a `texture_list`")
                .map_err(|e| e.with_help("a texture list holds its count, then `texture { }` blocks")),
        }
    }
}

/// Where a height field's heights come from.
enum HfSource {
    Grid { width: usize, depth: usize, heights: Vec<f32> },
}

/// The body of `height_field { }`.
struct HfBody<'b> {
    block: &'b Block,
    source: Option<(HfSource, Span)>,
    smooth: bool,
    water_level: f64,
    node: Option<ObjectNode>,
}

/// Height fields of more samples than this are refused (a 16k x 16k image).
const MAX_SAMPLES: usize = super::images::MAX_TEXELS;

impl HfBody<'_> {
    fn node(&mut self, _ev: &mut Evaluator<'_>) -> EvalResult<&mut ObjectNode> {
        if self.node.is_none() {
            let b = self.block;
            let Some((HfSource::Grid { width, depth, heights }, span)) = self.source.take() else {
                return error("this height_field has no heights", b.keyword, "nothing to build it from").map_err(|e| {
                    e.with_help(
                        "start it with `function W, H { ... }` or an image: `png \"file.png\"` or `\"file.png\"`",
                    )
                });
            };
            let hf = HeightField::new(width, depth, heights, self.smooth, self.water_level).map_err(|_| {
                Diagnostic::error(
                    "rayscene::parameters",
                    format!("this height field is {width} x {depth} samples"),
                    span,
                )
                .with_label("too small")
                .with_help("a height field needs at least 2 x 2 samples")
            })?;
            let prim = Primitive { shape: Shape::HeightField(Arc::new(hf)), base: DAffine3::IDENTITY };
            self.node = Some(ObjectNode::new(ObjectKind::Primitive(prim), b.span));
        }
        Ok(self.node.as_mut().expect("built above"))
    }

    fn finish(mut self, ev: &mut Evaluator<'_>) -> EvalResult<ObjectNode> {
        self.node(ev)?;
        Ok(self.node.take().expect("built above"))
    }

    fn late(&self, item: &Item) -> EvalResult<()> {
        if self.node.is_some() {
            return error("height field settings must come before its modifiers", item.span, "too late").map_err(|e| {
                e.with_help("write `smooth`, `water_level` and `hierarchy` before transforms and textures")
            });
        }
        Ok(())
    }

    /// `function W, H { f(x, y, z) }`: the function makes a W x H image whose row y = 0
    /// is the top, at z = 1, as with an image file: sample (i, j) is
    /// f(i / (W - 1), 1 - j / (H - 1), 0).
    fn function_grid(&mut self, ev: &mut Evaluator<'_>, e: &crate::syntax::ast::Expr) -> EvalResult<()> {
        let crate::syntax::ast::ExprKind::Function(def) = &e.kind else { unreachable!("checked by the caller") };
        let Some((w, h)) = &def.size else {
            return error("a height field's function needs its resolution", e.span, "no size")
                .map_err(|e| e.with_help("write it as `function 256, 256 { ... }`"));
        };
        let size = |ev: &mut Evaluator<'_>, x: &crate::syntax::ast::Expr| -> EvalResult<usize> {
            let n = ev.eval_float(x)?;
            if n.fract() != 0.0 || !(2.0..=65536.0).contains(&n) {
                return error(
                    format!("a height field's resolution is {n}"),
                    x.span,
                    "must be a whole number, 2 to 65536",
                );
            }
            Ok(n as usize)
        };
        let (width, depth) = (size(ev, w)?, size(ev, h)?);
        if width * depth > MAX_SAMPLES {
            return error(
                format!("a height field of {width} x {depth} samples is too large"),
                e.span,
                "too many samples",
            );
        }
        let f = match ev.function_value(def, e.span)? {
            Value::Function(f) => f,
            _ => return error("a height field needs a function of x, y and z", e.span, "not a function"),
        };
        if f.arity != 3 {
            return error("a height field's function takes x, y and z", e.span, "wrong parameters");
        }
        let mut heights = Vec::with_capacity(width * depth);
        for j in 0..depth {
            for i in 0..width {
                let y = (depth - 1 - j) as f64 / (depth - 1) as f64;
                let v = f.eval(&[i as f64 / (width - 1) as f64, y, 0.0]);
                heights.push(if v.is_finite() { v.clamp(0.0, 1.0) as f32 } else { 0.0 });
            }
        }
        self.source = Some((HfSource::Grid { width, depth, heights }, e.span));
        Ok(())
    }

    /// `png "file"` and the other image types: grey value / maximum.
    /// The heights from the image file `e` names, of type `kw` (`png "file.png"`) or,
    /// without one, of the type its extension says (`"file.png"`).
    fn image_grid(&mut self, ev: &mut Evaluator<'_>, kw: Option<Kw>, e: &crate::syntax::ast::Expr) -> EvalResult<()> {
        let file = ev.image_file(kw, e)?;
        let (width, depth) = (file.image.width() as usize, file.image.height() as usize);
        // As in POV-Ray, a paletted image's heights are its palette indices (out of 255),
        // whatever their colours; any other image's are its grey values.
        let height: Box<dyn Fn(usize, usize) -> f32> = match &file.indices {
            Some(indices) => Box::new(move |i, row| f32::from(indices[row * width + i]) / 255.0),
            None => {
                let grey = file.image.to_luma16();
                Box::new(move |i, row| f32::from(grey.get_pixel(i as u32, row as u32).0[0]) / 65535.0)
            }
        };
        // Image row 0 is the top, at z = 1.
        let mut heights = Vec::with_capacity(width * depth);
        for j in 0..depth {
            let row = depth - 1 - j;
            for i in 0..width {
                heights.push(height(i, row));
            }
        }
        self.source = Some((HfSource::Grid { width, depth, heights }, e.span));
        Ok(())
    }
}

impl Sink for HfBody<'_> {
    fn accept(&mut self, ev: &mut Evaluator<'_>, item: &Item) -> EvalResult<()> {
        match &item.kind {
            ItemKind::Value(e)
                if self.source.is_none()
                    && self.node.is_none()
                    && matches!(e.kind, crate::syntax::ast::ExprKind::Function(_)) =>
            {
                self.function_grid(ev, e)
            }
            ItemKind::Value(e) if self.source.is_none() && self.node.is_none() => self.image_grid(ev, None, e),
            ItemKind::Setting(s)
                if self.source.is_none() && self.node.is_none() && super::images::is_image_type(s.kw) =>
            {
                let e = ev.one_arg(s)?;
                self.image_grid(ev, Some(s.kw), e)
            }
            ItemKind::Setting(s) if s.kw == Kw::Smooth => {
                self.late(item)?;
                self.smooth = ev.flag(s)?;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::WaterLevel => {
                self.late(item)?;
                self.water_level = ev.setting_float(s)?;
                Ok(())
            }
            ItemKind::Setting(s) if s.kw == Kw::Hierarchy => {
                self.late(item)?;
                ev.flag(s).map(|_| ())
            }
            _ => {
                let node = self.node(ev)?;
                ev.object_modifier(node, item)
            }
        }
    }
}
