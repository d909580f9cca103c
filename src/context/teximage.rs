//! Texture images (GL 1.5 sections 3.8.1-3.8.3, 3.8.10, 6.1.4): glTexImage1D/2D/3D,
//! glTexSubImage*, glCopyTexImage*, glCopyTexSubImage*, glGetTexImage,
//! glGetTexLevelParameter, the compressed-image calls (no compressed formats are
//! offered, as the spec allows) and `GL_GENERATE_MIPMAP`. Client images go through the
//! pixel transfer path ([`crate::pixel`]); each level is stored as a shared
//! [`Image`], replaced (never changed in place) so that primitives recorded earlier keep
//! sampling what they were drawn with.

use std::sync::Arc;

use super::Context;
use super::draw_pixels::ReadKind;
use super::get::GetValue;
use crate::error::{GlError, GlResult};
use crate::fragment::to_unorm8;
use crate::gl_enums as gl;
use crate::pixel::{self, Pixels};
use crate::state::texture::{
    MAX_3D_TEXTURE_SIZE, MAX_CUBE_MAP_TEXTURE_SIZE, MAX_LEVELS, MAX_TEXTURE_SIZE, TextureObject,
    base_format, dim_index, image_target,
};
use crate::texture::{BaseFormat, Dim, Image, Texels};

/// Which texture an image call addresses: a real target, or a proxy (which only checks).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct ImageTarget {
    dim: Dim,
    face: usize,
    proxy: bool,
}

/// The image target of a call taking `dims`-dimensional images.
fn image_target_for(dims: u8, target: u32) -> GlResult<ImageTarget> {
    let (dim, face, proxy) = match target {
        gl::PROXY_TEXTURE_1D => (Dim::D1, 0, true),
        gl::PROXY_TEXTURE_2D => (Dim::D2, 0, true),
        gl::PROXY_TEXTURE_3D => (Dim::D3, 0, true),
        gl::PROXY_TEXTURE_CUBE_MAP => (Dim::Cube, 0, true),
        _ => {
            let (dim, face) = image_target(target).ok_or(GlError::InvalidEnum)?;
            (dim, face, false)
        }
    };
    let ok = match dims {
        1 => dim == Dim::D1,
        2 => dim == Dim::D2 || (dim == Dim::Cube && (proxy || target != gl::TEXTURE_CUBE_MAP)),
        _ => dim == Dim::D3,
    };
    if !ok {
        return Err(GlError::InvalidEnum);
    }
    Ok(ImageTarget { dim, face, proxy })
}

/// The largest size (without border) of a target's images.
fn max_size(dim: Dim) -> u32 {
    match dim {
        Dim::D3 => MAX_3D_TEXTURE_SIZE,
        Dim::Cube => MAX_CUBE_MAP_TEXTURE_SIZE,
        _ => MAX_TEXTURE_SIZE,
    }
}

/// Checks an image's level, size and border (GL_INVALID_VALUE), for `dims` dimensions.
fn check_image_size(t: ImageTarget, level: i32, size: [i32; 3], border: i32, dims: u8) -> GlResult {
    let max_level = max_size(t.dim).ilog2() as i32;
    if level < 0 || level > max_level || !(border == 0 || border == 1) {
        return Err(GlError::InvalidValue);
    }
    let limit = (max_size(t.dim) >> level).max(1) as i32 + 2 * border;
    for &s in &size[..dims as usize] {
        if s < 2 * border || s > limit {
            return Err(GlError::InvalidValue);
        }
    }
    if t.dim == Dim::Cube && size[0] != size[1] {
        return Err(GlError::InvalidValue);
    }
    Ok(())
}

/// Converts unpacked groups to texels of a base format (table 3.15's component selection,
/// stored expanded as [`BaseFormat`] says). GL_INVALID_OPERATION when depth and color
/// do not match.
fn texels(base: BaseFormat, px: Pixels) -> GlResult<Texels> {
    match (base, px) {
        (BaseFormat::Depth, Pixels::Depth(d)) => Ok(Texels::Depth(d)),
        (BaseFormat::Depth, _) | (_, Pixels::Depth(_)) => Err(GlError::InvalidOperation),
        (_, Pixels::Index(_)) => Err(GlError::InvalidEnum),
        (base, Pixels::Color(c)) => Ok(Texels::Color(
            c.iter().map(|&c| color_texel(base, c)).collect(),
        )),
    }
}

/// One color group as a texel of a base format.
fn color_texel(base: BaseFormat, c: [f32; 4]) -> [u8; 4] {
    let [r, g, b, a] = c.map(to_unorm8);
    match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance => [r, r, r, 255],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, b, 255],
        BaseFormat::Rgba | BaseFormat::Depth => [r, g, b, a],
    }
}

/// The next mipmap level of `img` (GL_GENERATE_MIPMAP): each texel the average of the
/// 2x2 (2x2x2 in 3D, 2 in 1D) block below it, rounded as Mesa rounds; borders are dropped
/// (the new level has none, as Mesa's).
fn next_level(img: &Image, dim: Dim) -> Image {
    let (w, h, d) = (img.inner_width(), img.inner_height(), img.inner_depth());
    let (nw, nh, nd) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
    let b = img.border;
    let (bh, bd) = (
        if img.height > 1 { b } else { 0 },
        if img.depth > 1 { b } else { 0 },
    );
    let at = |i: u32, j: u32, k: u32| ((k + bd) * img.height + j + bh) * img.width + i + b;
    let blocks = |n: u32, full: u32| -> Vec<u32> {
        if full > 1 {
            vec![2 * n, 2 * n + 1]
        } else {
            vec![n.min(full - 1)]
        }
    };
    let _ = dim;
    let mut sources = Vec::with_capacity((nw * nh * nd) as usize);
    for k in 0..nd {
        for j in 0..nh {
            for i in 0..nw {
                let mut idx = Vec::with_capacity(8);
                for kk in blocks(k, d) {
                    for jj in blocks(j, h) {
                        for ii in blocks(i, w) {
                            idx.push(at(ii.min(w - 1), jj.min(h - 1), kk.min(d - 1)) as usize);
                        }
                    }
                }
                sources.push(idx);
            }
        }
    }
    let texels = match &img.texels {
        Texels::Color(t) => Texels::Color(
            sources
                .iter()
                .map(|idx| {
                    let n = idx.len() as u32;
                    std::array::from_fn(|c| {
                        let sum: u32 = idx.iter().map(|&i| t[i][c] as u32).sum();
                        ((sum + n / 2) / n) as u8
                    })
                })
                .collect(),
        ),
        Texels::Depth(t) => Texels::Depth(
            sources
                .iter()
                .map(|idx| idx.iter().map(|&i| t[i]).sum::<f32>() / idx.len() as f32)
                .collect(),
        ),
    };
    Image {
        width: nw,
        height: if img.height > 1 { nh } else { 1 },
        depth: if img.depth > 1 { nd } else { 1 },
        border: 0,
        internal_format: img.internal_format,
        base: img.base,
        texels,
        cache: Default::default(),
    }
}

/// Regenerates the levels above the base level of a face (GL_GENERATE_MIPMAP, 1.4).
fn generate_mipmaps(o: &mut TextureObject, face: usize) {
    let Some(dim) = o.dim else { return };
    let base = o.base_level.max(0) as usize;
    let Some(mut img) = o.image(face, base).cloned() else {
        return;
    };
    let mut level = base;
    while (img.inner_width() > 1 || img.inner_height() > 1 || img.inner_depth() > 1)
        && level + 1 < MAX_LEVELS
        && (level as i32) < o.max_level
    {
        level += 1;
        img = Arc::new(next_level(&img, dim));
        o.set_image(face, level, Some(img.clone()));
    }
}

/// Component sizes (r, g, b, a, luminance, intensity, depth) of a stored image.
fn component_sizes(base: BaseFormat) -> [i64; 7] {
    match base {
        BaseFormat::Alpha => [0, 0, 0, 8, 0, 0, 0],
        BaseFormat::Luminance => [0, 0, 0, 0, 8, 0, 0],
        BaseFormat::LuminanceAlpha => [0, 0, 0, 8, 8, 0, 0],
        BaseFormat::Intensity => [0, 0, 0, 0, 0, 8, 0],
        BaseFormat::Rgb => [8, 8, 8, 0, 0, 0, 0],
        BaseFormat::Rgba => [8, 8, 8, 8, 0, 0, 0],
        BaseFormat::Depth => [0, 0, 0, 0, 0, 0, 24],
    }
}

impl Context {
    /// Stores a level of the texture `t` addresses (or, for a proxy, its size only),
    /// generating mipmaps if asked.
    fn store_image(&mut self, t: ImageTarget, level: usize, img: Image) {
        if t.proxy {
            let o = &mut self.texture.proxies[dim_index(t.dim)];
            o.set_image(t.face, level, Some(Arc::new(img)));
            return;
        }
        let o = self.texture.bound_mut(t.dim);
        o.set_image(t.face, level, Some(Arc::new(img)));
        if o.generate_mipmap && level as i32 == o.base_level {
            generate_mipmaps(o, t.face);
        }
        self.dirty();
    }

    /// The bytes a client image of this size, format and type spans under the unpack
    /// modes.
    pub fn unpack_size(&self, dims: u8, size: [i32; 3], format: u32, ty: u32) -> GlResult<usize> {
        pixel::image_size(
            &self.image_unpack(dims),
            size[0],
            size[1],
            size[2],
            format,
            ty,
        )
    }

    /// The unpack modes for a `dims`-dimensional image (SKIP_IMAGES and IMAGE_HEIGHT only
    /// apply to 3D images).
    fn image_unpack(&self, dims: u8) -> crate::state::PixelStore {
        if dims == 3 {
            self.unpack
        } else {
            self.unpack.without_images()
        }
    }

    /// The pack modes for an image of dimensionality `dim` (as [`Context::image_unpack`]).
    fn image_pack(&self, dim: Dim) -> crate::state::PixelStore {
        if dim == Dim::D3 {
            self.pack
        } else {
            self.pack.without_images()
        }
    }

    /// `glTexImage1D/2D/3D` (`dims` 1, 2 or 3; unused sizes 1): `data` None for a null
    /// pointer (the image's contents are then undefined: zero here). A proxy target only
    /// checks (a size the GL cannot hold leaves the proxy's level empty).
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(
        &mut self,
        dims: u8,
        target: u32,
        level: i32,
        internal_format: i32,
        size: [i32; 3],
        border: i32,
        format: u32,
        ty: u32,
        data: Option<&[u8]>,
    ) -> GlResult {
        let t = image_target_for(dims, target)?;
        self.outside_begin_end()?;
        let base = base_format(internal_format).ok_or(GlError::InvalidValue)?;
        let store = self.image_unpack(dims);
        pixel::image_size(&store, size[0], size[1], size[2], format, ty)?;
        if format == gl::STENCIL_INDEX {
            return Err(GlError::InvalidEnum);
        }
        if (base == BaseFormat::Depth) != (format == gl::DEPTH_COMPONENT)
            || (base == BaseFormat::Depth && matches!(t.dim, Dim::D3 | Dim::Cube))
        {
            return Err(GlError::InvalidOperation);
        }
        if let Err(e) = check_image_size(t, level, size, border, dims) {
            if t.proxy && e == GlError::InvalidValue && level >= 0 {
                // A proxy of a size too large is not an error: the level is just empty.
                self.texture.proxies[dim_index(t.dim)].set_image(t.face, level as usize, None);
                return Ok(());
            }
            return Err(e);
        }
        let [w, h, d] = size;
        let n = (w * h * d) as usize;
        let px = match data {
            Some(bytes) if !t.proxy => {
                pixel::unpack(&store, &self.transfer, w, h, d, format, ty, bytes)?
            }
            _ if base == BaseFormat::Depth => Pixels::Depth(vec![0.0; n]),
            _ => Pixels::Color(vec![[0.0, 0.0, 0.0, 0.0]; n]),
        };
        let texels = texels(base, px)?;
        self.store_image(
            t,
            level as usize,
            Image {
                width: w as u32,
                height: h as u32,
                depth: d as u32,
                border: border as u32,
                internal_format,
                base,
                texels,
                cache: Default::default(),
            },
        );
        Ok(())
    }

    /// The image a sub-image call replaces part of: GL_INVALID_OPERATION when the level
    /// has none, GL_INVALID_VALUE for a region outside it (offsets count from -border).
    fn sub_image_target(
        &mut self,
        dims: u8,
        target: u32,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
    ) -> GlResult<(ImageTarget, Arc<Image>)> {
        let t = image_target_for(dims, target)?;
        if t.proxy {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        if level < 0 || level as usize >= MAX_LEVELS {
            return Err(GlError::InvalidValue);
        }
        let img = self
            .texture
            .bound_mut(t.dim)
            .image(t.face, level as usize)
            .cloned()
            .ok_or(GlError::InvalidOperation)?;
        let b = img.border as i32;
        let extent = [img.width as i32, img.height as i32, img.depth as i32];
        for i in 0..dims as usize {
            let lo = if extent[i] > 1 || i == 0 { -b } else { 0 };
            let hi = extent[i] + lo;
            if size[i] < 0 || offset[i] < lo || offset[i] + size[i] > hi {
                return Err(GlError::InvalidValue);
            }
        }
        Ok((t, img))
    }

    /// Writes groups into a region of an image copy and stores it.
    fn replace_region(
        &mut self,
        t: ImageTarget,
        level: i32,
        img: &Image,
        offset: [i32; 3],
        size: [i32; 3],
        px: Pixels,
    ) -> GlResult {
        let new = texels(img.base, px)?;
        let mut out = img.clone();
        let b = img.border as i32;
        let origin = [
            offset[0] + b,
            offset[1] + if img.height > 1 { b } else { 0 },
            offset[2] + if img.depth > 1 { b } else { 0 },
        ];
        let [w, h, d] = size;
        let mut src = 0usize;
        for k in 0..d {
            for j in 0..h {
                for i in 0..w {
                    let dst = (((origin[2] + k) as u32 * img.height + (origin[1] + j) as u32)
                        * img.width
                        + (origin[0] + i) as u32) as usize;
                    match (&mut out.texels, &new) {
                        (Texels::Color(o), Texels::Color(n)) => o[dst] = n[src],
                        (Texels::Depth(o), Texels::Depth(n)) => o[dst] = n[src],
                        _ => return Err(GlError::InvalidOperation),
                    }
                    src += 1;
                }
            }
        }
        self.store_image(t, level as usize, out);
        Ok(())
    }

    /// `glTexSubImage1D/2D/3D`.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(
        &mut self,
        dims: u8,
        target: u32,
        level: i32,
        offset: [i32; 3],
        size: [i32; 3],
        format: u32,
        ty: u32,
        data: &[u8],
    ) -> GlResult {
        let (t, img) = self.sub_image_target(dims, target, level, offset, size)?;
        let store = self.image_unpack(dims);
        pixel::image_size(&store, size[0], size[1], size[2], format, ty)?;
        if format == gl::STENCIL_INDEX {
            return Err(GlError::InvalidEnum);
        }
        if (img.base == BaseFormat::Depth) != (format == gl::DEPTH_COMPONENT) {
            return Err(GlError::InvalidOperation);
        }
        let px = pixel::unpack(
            &store,
            &self.transfer,
            size[0],
            size[1],
            size[2],
            format,
            ty,
            data,
        )?;
        self.replace_region(t, level, &img, offset, size, px)
    }

    /// The groups of a framebuffer rectangle for a copy into a texture: colors of the
    /// read buffer, or depths, after the pixel transfer operations (pixels outside the
    /// framebuffer are undefined: zero here).
    fn read_rect(&mut self, x: i32, y: i32, w: i32, h: i32, depth: bool) -> GlResult<Pixels> {
        if depth && !self.render.has_depth() {
            return Err(GlError::InvalidOperation);
        }
        let kind = if depth {
            ReadKind::Depth
        } else {
            ReadKind::Color
        };
        let ((dx, dy), (cw, ch), inside) = self.read_framebuffer_rect(kind, x, y, w, h);
        let (w, h) = (w.max(0) as usize, h.max(0) as usize);
        // The pixel at (col, row) of the rectangle, if inside the framebuffer: its index in
        // `inside`.
        let at = |col: usize, row: usize| {
            (col >= dx && col < dx + cw && row >= dy && row < dy + ch)
                .then(|| (row - dy) * cw + col - dx)
        };
        let t = &self.transfer;
        Ok(match inside {
            Pixels::Depth(d) => Pixels::Depth(
                (0..w * h)
                    .map(|i| {
                        at(i % w, i / w)
                            .and_then(|k| d.get(k).copied())
                            .unwrap_or(0.0)
                    })
                    .map(|v| pixel::transfer::depth(t, v))
                    .collect(),
            ),
            Pixels::Color(c) => Pixels::Color(
                (0..w * h)
                    .map(|i| {
                        at(i % w, i / w)
                            .and_then(|k| c.get(k).copied())
                            .unwrap_or([0.0; 4])
                    })
                    .map(|v| pixel::transfer::color(t, v))
                    .collect(),
            ),
            Pixels::Index(_) => return Err(GlError::InvalidOperation),
        })
    }

    /// `glCopyTexImage1D/2D` (`height` 1 for 1D).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_image(
        &mut self,
        dims: u8,
        target: u32,
        level: i32,
        internal_format: u32,
        x: i32,
        y: i32,
        width: i32,
        height: i32,
        border: i32,
    ) -> GlResult {
        let t = image_target_for(dims, target)?;
        if t.proxy {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        let base = base_format(internal_format as i32)
            .filter(|_| !(1..=4).contains(&internal_format))
            .ok_or(GlError::InvalidValue)?;
        check_image_size(t, level, [width, height, 1], border, dims)?;
        let px = self.read_rect(x, y, width, height, base == BaseFormat::Depth)?;
        let texels = texels(base, px)?;
        self.store_image(
            t,
            level as usize,
            Image {
                width: width as u32,
                height: height as u32,
                depth: 1,
                border: border as u32,
                internal_format: internal_format as i32,
                base,
                texels,
                cache: Default::default(),
            },
        );
        Ok(())
    }

    /// `glCopyTexSubImage1D/2D/3D` (`offset[2]` the 3D layer).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_tex_sub_image(
        &mut self,
        dims: u8,
        target: u32,
        level: i32,
        offset: [i32; 3],
        x: i32,
        y: i32,
        width: i32,
        height: i32,
    ) -> GlResult {
        let size = [width, height, 1];
        let mut check = size;
        if dims == 3 {
            check[2] = 1;
        }
        let (t, img) = self.sub_image_target(dims, target, level, offset, check)?;
        let px = self.read_rect(x, y, width, height, img.base == BaseFormat::Depth)?;
        self.replace_region(t, level, &img, offset, size, px)
    }

    /// `glGetTexImage`: the level's texels packed with the pack store modes into `out`
    /// (which must hold [`Context::tex_image_size`] bytes).
    pub fn get_tex_image(
        &mut self,
        target: u32,
        level: i32,
        format: u32,
        ty: u32,
        out: &mut [u8],
    ) -> GlResult {
        let (dim, face) = image_target(target).ok_or(GlError::InvalidEnum)?;
        if target == gl::TEXTURE_CUBE_MAP {
            return Err(GlError::InvalidEnum);
        }
        self.outside_begin_end()?;
        if level < 0 || level as usize >= MAX_LEVELS {
            return Err(GlError::InvalidValue);
        }
        if matches!(format, gl::STENCIL_INDEX | gl::COLOR_INDEX) {
            return Err(GlError::InvalidEnum);
        }
        let Some(img) = self
            .texture
            .bound(self.texture.active, dim)
            .image(face, level as usize)
        else {
            // No image: nothing is returned.
            return pixel::image_size(&self.image_pack(dim), 0, 0, 0, format, ty).map(|_| ());
        };
        let img = img.clone();
        let (w, h, d) = (img.width as i32, img.height as i32, img.depth as i32);
        let px = match &img.texels {
            Texels::Depth(v) => {
                if format != gl::DEPTH_COMPONENT {
                    return Err(GlError::InvalidOperation);
                }
                Pixels::Depth(v.clone())
            }
            Texels::Color(v) => {
                if format == gl::DEPTH_COMPONENT {
                    return Err(GlError::InvalidOperation);
                }
                // Components the base format lacks read as 0 (alpha 1); luminance is R.
                Pixels::Color(
                    v.iter()
                        .map(|t| {
                            let c = t.map(|c| c as f32 / 255.0);
                            match img.base {
                                BaseFormat::Alpha => [0.0, 0.0, 0.0, c[3]],
                                BaseFormat::Luminance => [c[0], 0.0, 0.0, 1.0],
                                BaseFormat::LuminanceAlpha => [c[0], 0.0, 0.0, c[3]],
                                BaseFormat::Intensity => [c[0], 0.0, 0.0, c[3]],
                                BaseFormat::Rgb => [c[0], c[1], c[2], 1.0],
                                _ => c,
                            }
                        })
                        .collect(),
                )
            }
        };
        // Packing applies no transfer operations to texture images (section 6.1.4).
        let none = crate::state::PixelTransfer::default();
        pixel::pack(&self.image_pack(dim), &none, w, h, d, format, ty, &px, out)
    }

    /// The bytes glGetTexImage writes for these arguments (0 when the level is empty).
    pub fn tex_image_size(&self, target: u32, level: i32, format: u32, ty: u32) -> usize {
        let Some((dim, face)) = image_target(target) else {
            return 0;
        };
        let img = usize::try_from(level)
            .ok()
            .and_then(|l| self.texture.bound(self.texture.active, dim).image(face, l));
        match img {
            Some(i) => pixel::image_size(
                &self.image_pack(dim),
                i.width as i32,
                i.height as i32,
                i.depth as i32,
                format,
                ty,
            )
            .unwrap_or(0),
            None => 0,
        }
    }

    /// `glGetTexLevelParameter{if}v`.
    pub fn get_tex_level_parameter(
        &self,
        target: u32,
        level: i32,
        pname: u32,
    ) -> GlResult<GetValue> {
        let (dim, face, proxy) = match target {
            gl::PROXY_TEXTURE_1D => (Dim::D1, 0, true),
            gl::PROXY_TEXTURE_2D => (Dim::D2, 0, true),
            gl::PROXY_TEXTURE_3D => (Dim::D3, 0, true),
            gl::PROXY_TEXTURE_CUBE_MAP => (Dim::Cube, 0, true),
            gl::TEXTURE_CUBE_MAP => return Err(GlError::InvalidEnum),
            _ => {
                let (d, f) = image_target(target).ok_or(GlError::InvalidEnum)?;
                (d, f, false)
            }
        };
        self.outside_begin_end()?;
        if level < 0 || level as usize >= MAX_LEVELS {
            return Err(GlError::InvalidValue);
        }
        let obj = if proxy {
            &self.texture.proxies[dim_index(dim)]
        } else {
            self.texture.bound(self.texture.active, dim)
        };
        let img = obj.image(face, level as usize);
        let i = |v: i64| Ok(GetValue::Int(vec![v]));
        let sizes = img.map_or([0; 7], |m| component_sizes(m.base));
        match pname {
            gl::TEXTURE_WIDTH => i(img.map_or(0, |m| m.width as i64)),
            gl::TEXTURE_HEIGHT => i(img.map_or(0, |m| m.height as i64)),
            gl::TEXTURE_DEPTH => i(img.map_or(0, |m| m.depth as i64)),
            gl::TEXTURE_BORDER => i(img.map_or(0, |m| m.border as i64)),
            gl::TEXTURE_INTERNAL_FORMAT => i(img.map_or(1, |m| m.internal_format as i64)),
            gl::TEXTURE_RED_SIZE => i(sizes[0]),
            gl::TEXTURE_GREEN_SIZE => i(sizes[1]),
            gl::TEXTURE_BLUE_SIZE => i(sizes[2]),
            gl::TEXTURE_ALPHA_SIZE => i(sizes[3]),
            gl::TEXTURE_LUMINANCE_SIZE => i(sizes[4]),
            gl::TEXTURE_INTENSITY_SIZE => i(sizes[5]),
            gl::TEXTURE_DEPTH_SIZE => i(sizes[6]),
            gl::TEXTURE_COMPRESSED => Ok(GetValue::Bool(vec![false])),
            gl::TEXTURE_COMPRESSED_IMAGE_SIZE => Err(GlError::InvalidOperation),
            _ => Err(GlError::InvalidEnum),
        }
    }

    /// `glCompressedTexImage*`: softgl offers no compressed formats
    /// (`GL_NUM_COMPRESSED_TEXTURE_FORMATS` is 0), so every format is GL_INVALID_ENUM.
    pub fn compressed_tex_image(&mut self, dims: u8, target: u32) -> GlResult {
        image_target_for(dims, target)?;
        self.outside_begin_end()?;
        Err(GlError::InvalidEnum)
    }

    /// `glCompressedTexSubImage*`: no image can be compressed, so GL_INVALID_OPERATION
    /// (after the target check).
    pub fn compressed_tex_sub_image(&mut self, dims: u8, target: u32) -> GlResult {
        image_target_for(dims, target)?;
        self.outside_begin_end()?;
        Err(GlError::InvalidOperation)
    }

    /// `glGetCompressedTexImage`: no image is compressed.
    pub fn get_compressed_tex_image(&mut self, target: u32) -> GlResult {
        image_target(target).ok_or(GlError::InvalidEnum)?;
        self.outside_begin_end()?;
        Err(GlError::InvalidOperation)
    }
}
