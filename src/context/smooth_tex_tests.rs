//! Textured `GL_LINE_SMOOTH` lines and `GL_POLYGON_SMOOTH` polygons through the Rust API:
//! where a pixel is fully covered, its color is the aliased primitive's (the same
//! perspective-correct texture coordinates at the pixel center, the same level of
//! detail); where it is partly covered, the texture's alpha is multiplied by the coverage.

use super::*;
use crate::gl_enums as gl;

const SIZE: u32 = 32;

/// A 32 x 32 context, glOrtho(0, 32, 0, 32), with a mipmapped 16 x 16 texture whose levels
/// are solid, distinct colors (so a pixel's color tells its level of detail), trilinear,
/// GL_REPLACE.
fn ctx() -> Context {
    let mut c = Context::new(ContextConfig::new(SIZE, SIZE));
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, SIZE as f64, 0.0, SIZE as f64, -1.0, 1.0)
        .unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    let levels: [[u8; 4]; 5] = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
        [0, 255, 255, 255],
    ];
    let name = c.gen_textures(1).unwrap()[0];
    c.bind_texture(gl::TEXTURE_2D, name).unwrap();
    for (l, rgba) in levels.iter().enumerate() {
        let n = 16 >> l;
        // A checker of the level's color and its half, so coordinates matter too.
        let mut data = Vec::new();
        for j in 0..n {
            for i in 0..n {
                let mut half = rgba.map(|v| v / 2 + 20);
                half[3] = 255;
                data.extend_from_slice(if (i + j) % 2 == 0 { rgba } else { &half });
            }
        }
        c.tex_image(
            2,
            gl::TEXTURE_2D,
            l as i32,
            gl::RGBA as i32,
            [n, n, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&data),
        )
        .unwrap();
    }
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        &[gl::LINEAR_MIPMAP_LINEAR as f32],
    )
    .unwrap();
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::REPLACE as f32])
        .unwrap();
    c.enable(gl::TEXTURE_2D).unwrap();
    c
}

fn frame(c: &mut Context) -> Vec<[u8; 4]> {
    let fb = c.framebuffer();
    (0..SIZE * SIZE)
        .map(|i| fb.pixel(i % SIZE, i / SIZE))
        .collect()
}

/// A quad in perspective from (2, 3) to (30, 29): w 1 on the left, 4 on the right (x and
/// y scaled by w, so the window positions are those), texture coordinates 0..6 in s,
/// 0..3 in t: minified more and more to the right.
fn perspective_quad(c: &mut Context) {
    c.begin(gl::QUADS).unwrap();
    for &(x, y, w, s, t) in &[
        (2.0f32, 3.0f32, 1.0f32, 0.0f32, 0.0f32),
        (30.0, 3.0, 4.0, 6.0, 0.0),
        (30.0, 29.0, 4.0, 6.0, 3.0),
        (2.0, 29.0, 1.0, 0.0, 3.0),
    ] {
        c.tex_coord4f(s, t, 0.0, 1.0);
        c.vertex4f(x * w, y * w, 0.0, w);
    }
    c.end().unwrap();
}

fn close(a: [u8; 4], b: [u8; 4], tol: u8) -> bool {
    (0..3).all(|i| a[i].abs_diff(b[i]) <= tol)
}

#[test]
fn smooth_polygons_are_textured_as_aliased_ones() {
    let mut c = ctx();
    perspective_quad(&mut c);
    let aliased = frame(&mut c);
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.enable(gl::POLYGON_SMOOTH).unwrap();
    perspective_quad(&mut c);
    let smooth = frame(&mut c);
    // The quad's edges are on pixel edges: it covers columns 2..30, rows 3..29 fully,
    // nothing else.
    let mut levels_seen = std::collections::HashSet::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let i = (y * SIZE + x) as usize;
            let inside = (2..30).contains(&x) && (3..29).contains(&y);
            if !inside {
                assert_eq!(smooth[i], [0; 4], "({x}, {y}) outside");
                continue;
            }
            // The shared diagonal: each triangle writes its own (clamped) varyings and
            // coverage there, so only pixels off it are compared with the aliased quad.
            let (u, v) = ((x as f32 + 0.5 - 2.0) / 28.0, (y as f32 + 0.5 - 3.0) / 26.0);
            if (u - v).abs() < 0.06 {
                continue;
            }
            assert!(
                close(smooth[i], aliased[i], 2),
                "({x}, {y}): smooth {:?}, aliased {:?}",
                smooth[i],
                aliased[i]
            );
            assert_eq!(smooth[i][3], 255, "({x}, {y}) fully covered");
            levels_seen.insert(smooth[i][..3].to_vec());
        }
    }
    // The texture is there (several levels and texels), not the untextured white.
    assert!(levels_seen.len() > 10, "{}", levels_seen.len());
    assert!(!levels_seen.contains(&vec![255, 255, 255]));
}

#[test]
fn smooth_polygon_edges_multiply_the_texture_alpha_by_the_coverage() {
    let mut c = ctx();
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        &[gl::NEAREST as f32],
    )
    .unwrap();
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MAG_FILTER,
        &[gl::NEAREST as f32],
    )
    .unwrap();
    c.enable(gl::POLYGON_SMOOTH).unwrap();
    // A triangle whose lower edge runs through row 4's centers (y = 4.5): that row is
    // half covered; GL_REPLACE takes the texture's alpha 1, times the coverage.
    c.begin(gl::TRIANGLES).unwrap();
    for &(x, y) in &[(2.0f32, 4.5f32), (30.0, 4.5), (16.0, 30.0)] {
        c.tex_coord4f(x / 32.0, y / 32.0, 0.0, 1.0);
        c.vertex2f(x, y);
    }
    c.end().unwrap();
    let f = frame(&mut c);
    let at = |x: u32, y: u32| f[(y * SIZE + x) as usize];
    assert_eq!(at(16, 4)[3], 128); // 0.5 * 255, ties to even
    assert_eq!(at(16, 5)[3], 255);
    assert_eq!(at(16, 3), [0; 4]);
    // Its color is the texture's (base level: magnified), not the white vertex color.
    assert!(close(at(16, 4), at(16, 5), 0) || close(at(16, 4), at(17, 5), 0));
    assert_ne!(at(16, 5)[..3], [255, 255, 255]);
}

/// A segment in perspective from (2, 10.5) to (30, 10.5), w 1 to 4, s 0..6: width 1
/// through row 10's centers, or width 3.
fn perspective_line(c: &mut Context) {
    c.begin(gl::LINES).unwrap();
    for &(x, w, s) in &[(2.0f32, 1.0f32, 0.0f32), (30.0, 4.0, 6.0)] {
        c.tex_coord4f(s, 0.3, 0.0, 1.0);
        c.vertex4f(x * w, 10.5 * w, 0.0, w);
    }
    c.end().unwrap();
}

#[test]
fn smooth_lines_are_textured_as_aliased_ones() {
    let mut c = ctx();
    perspective_line(&mut c);
    let aliased = frame(&mut c);
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.enable(gl::LINE_SMOOTH).unwrap();
    perspective_line(&mut c);
    let smooth = frame(&mut c);
    let mut colors = std::collections::HashSet::new();
    for x in 0..SIZE {
        let i = (10 * SIZE + x) as usize;
        if (2..30).contains(&x) {
            // Width 1 through the centers: full coverage, the aliased line's texels and
            // level of detail.
            assert!(
                close(smooth[i], aliased[i], 2),
                "x {x}: smooth {:?}, aliased {:?}",
                smooth[i],
                aliased[i]
            );
            assert_eq!(smooth[i][3], 255);
            colors.insert(smooth[i][..3].to_vec());
        } else {
            assert_eq!(smooth[i], [0; 4], "x {x}");
        }
        assert_eq!(smooth[(9 * SIZE + x) as usize], [0; 4]);
        assert_eq!(smooth[(11 * SIZE + x) as usize], [0; 4]);
    }
    assert!(colors.len() > 5, "{}", colors.len());
    // Width 2 through the centers: rows 9 and 11 half covered, with the row's colors.
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.line_width(2.0).unwrap();
    perspective_line(&mut c);
    let wide = frame(&mut c);
    for x in 3..29 {
        let (mid, below, above) = (
            wide[(10 * SIZE + x) as usize],
            wide[(9 * SIZE + x) as usize],
            wide[(11 * SIZE + x) as usize],
        );
        assert_eq!(mid[3], 255, "x {x}");
        assert_eq!((below[3], above[3]), (128, 128), "x {x}");
        assert!(close(below, mid, 0) && close(above, mid, 0), "x {x}");
    }
}
