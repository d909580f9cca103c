//! Hand-computed cases of GLU's image arithmetic (the C comparison against the system's
//! libGLU is `tests/glu_images.rs`).
use super::*;
use crate::ContextConfig;

fn tight() -> PixelStore {
    PixelStore {
        alignment: 1,
        ..PixelStore::default()
    }
}

#[allow(clippy::too_many_arguments)] // gluScaleImage's own argument list, plus the size
fn scale(
    format: u32,
    win: i32,
    hin: i32,
    tin: u32,
    data: &[u8],
    wout: i32,
    hout: i32,
    tout: u32,
    n: usize,
) -> (i32, Vec<u8>) {
    let mut out = vec![0xa5u8; n];
    let r = scale_image_with(
        &tight(),
        &tight(),
        format,
        win,
        hin,
        tin,
        data,
        wout,
        hout,
        tout,
        &mut out,
    );
    (r, out)
}

#[test]
fn scale_2x2_to_1x1_is_the_rounded_mean_through_16_bits() {
    // 16-bit sums: 10, 20, 30, 41 (x 257) = 25957, 0.25 each: (25957 + 0.5) / 1 -> the
    // halving shortcut: (2570 + 5140 + 7710 + 10537 + 2) / 4 = 6489 -> >> 8 = 25.
    let (r, out) = scale(
        gl::LUMINANCE,
        2,
        2,
        gl::UNSIGNED_BYTE,
        &[10, 20, 30, 41],
        1,
        1,
        gl::UNSIGNED_BYTE,
        2,
    );
    assert_eq!(r, 0);
    assert_eq!(out, [25, 0xa5]);
}

#[test]
fn scale_3x3_to_2x2_box_filter() {
    // Each output pixel covers 1.5 x 1.5 input pixels: weights 1, .5, .5, .25 over 2.25.
    // Top-left: (0 + 100*.5 + 0*.5 + 200*.25) * 257 / 2.25 = 11422.2 (+0.5 -> 11422),
    // >> 8 = 44.
    let img = [0, 100, 0, 0, 200, 0, 0, 0, 0];
    let (r, out) = scale(
        gl::LUMINANCE,
        3,
        3,
        gl::UNSIGNED_BYTE,
        &img,
        2,
        2,
        gl::UNSIGNED_BYTE,
        4,
    );
    assert_eq!(r, 0);
    // By symmetry all four share the centre pixel and one edge pixel of 100 or 0.
    assert_eq!(out[0], 44);
    assert_eq!(out[1], 44);
    // Bottom row: (0*.5... + 200*.25) * 257 / 2.25 = 5711 -> 22.
    assert_eq!(out[2], 22);
    assert_eq!(out[3], 22);
}

#[test]
fn scale_errors_as_glu() {
    let d = [0u8; 16];
    assert_eq!(
        scale(
            gl::RGB,
            0,
            1,
            gl::UNSIGNED_BYTE,
            &d,
            1,
            1,
            gl::UNSIGNED_BYTE,
            4
        )
        .0,
        0
    );
    assert_eq!(
        scale(
            gl::RGB,
            -1,
            1,
            gl::UNSIGNED_BYTE,
            &d,
            1,
            1,
            gl::UNSIGNED_BYTE,
            4
        )
        .0,
        GLU_INVALID_VALUE as i32
    );
    assert_eq!(
        scale(gl::RGB, 1, 1, gl::DOUBLE, &d, 1, 1, gl::UNSIGNED_BYTE, 4).0,
        GLU_INVALID_ENUM as i32
    );
    assert_eq!(
        scale(
            0x1234,
            1,
            1,
            gl::UNSIGNED_BYTE,
            &d,
            1,
            1,
            gl::UNSIGNED_BYTE,
            4
        )
        .0,
        GLU_INVALID_ENUM as i32
    );
    assert_eq!(
        scale(
            gl::RGBA,
            1,
            1,
            gl::UNSIGNED_SHORT_5_6_5,
            &d,
            1,
            1,
            gl::UNSIGNED_BYTE,
            4
        )
        .0,
        GLU_INVALID_OPERATION as i32
    );
    // Working images memory cannot hold: GLU_OUT_OF_MEMORY, not an abort.
    assert_eq!(
        scale(
            gl::RGB,
            1,
            1,
            gl::UNSIGNED_BYTE,
            &d,
            1 << 30,
            1 << 30,
            gl::UNSIGNED_BYTE,
            4
        )
        .0,
        GLU_OUT_OF_MEMORY as i32
    );
}

#[test]
fn scale_packed_565() {
    // Two pixels, pure red (31 << 11) and pure blue (31), scaled 2x1 -> 1x1 (not the 2:1
    // shortcut, which needs both sizes halved). In 16 bits red is 65535 and 0 with
    // weights 1 and 1: (65535 + 0.5) / 2 = 32767 (truncated); shove565:
    // 32767 / 65535 * 31 + 0.5 = 15.9998 -> 15. Blue the same; green 0.
    let img: Vec<u8> = [0xf800u16, 0x001f]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    let (r, out) = scale(
        gl::RGB,
        2,
        1,
        gl::UNSIGNED_SHORT_5_6_5,
        &img,
        1,
        1,
        gl::UNSIGNED_SHORT_5_6_5,
        2,
    );
    assert_eq!(r, 0);
    assert_eq!(u16::from_ne_bytes([out[0], out[1]]), (15 << 11) | 15);
}

#[test]
fn halving_bytes_rounds_up_at_half() {
    // (a + b + c + d + 2) / 4: (1 + 2 + 3 + 4 + 2) / 4 = 3; (0 + 0 + 0 + 1 + 2) / 4 = 0.
    let src = [1, 0, 2, 0, 3, 0, 4, 1];
    // Two components (LUMINANCE_ALPHA), 2x2, rows of 4 bytes.
    let out = halve_typed(Elem::U8, 2, 2, 2, &src, 4, 2, false);
    assert_eq!(out, [3, 0]);
}

#[test]
fn halving_odd_sizes_follows_glu_rows() {
    // 3x2 -> 1x1: one 2x2 block (columns 0-1), column 2 ignored.
    let src = [10, 20, 250, 30, 40, 250];
    assert_eq!(
        halve_typed(Elem::U8, 1, 3, 2, &src, 3, 1, false),
        [(10 + 20 + 30 + 40 + 2) / 4]
    );
    // 5x1 -> 2x1: pairs (a + b) / 2, truncated; the fifth pixel ignored.
    let src = [1, 2, 3, 6, 9];
    assert_eq!(halve_typed(Elem::U8, 1, 5, 1, &src, 5, 1, false), [1, 4]);
    // 1x3 -> 1x1 (a column).
    let src = [7u8, 8, 9];
    assert_eq!(halve_typed(Elem::U8, 1, 1, 3, &src, 1, 1, false), [7]);
    // 5x4 -> 2x2: GLU steps 2 rows minus one group after each row pair, so the second
    // output row starts one pixel to the left of row 2.
    let src: Vec<u8> = (0..20).map(|i| i as u8 * 10).collect();
    let out = halve_typed(Elem::U8, 1, 5, 4, &src, 5, 1, false);
    let avg = |a: u32, b: u32, c: u32, d: u32| ((a + b + c + d + 2) / 4) as u8;
    assert_eq!(out[0], avg(0, 10, 50, 60));
    assert_eq!(out[2], avg(90, 100, 140, 150));
}

#[test]
fn nearest_power_and_log_as_glu() {
    assert_eq!(nearest_power(100), 128);
    assert_eq!(nearest_power(60), 64);
    assert_eq!(nearest_power(80), 64);
    assert_eq!(nearest_power(96), 128);
    assert_eq!(nearest_power(1), 1);
    assert_eq!(compute_log(64), 6);
    assert_eq!(compute_log(6), -1);
}

#[test]
fn build_2d_mipmaps_of_a_non_power_of_two_image() {
    let mut ctx = Context::new(ContextConfig::new(8, 8));
    ctx.pixel_store(gl::UNPACK_ALIGNMENT, 1).unwrap();
    let img: Vec<u8> = (0..5 * 3 * 3).map(|i| (i * 7) as u8).collect();
    let r = build_2d_mipmaps(
        &mut ctx,
        gl::TEXTURE_2D,
        gl::RGB as i32,
        5,
        3,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        &img,
    );
    assert_eq!(r, 0);
    let size = |ctx: &Context, level: i32, pname: u32| match ctx.get_tex_level_parameter(
        gl::TEXTURE_2D,
        level,
        pname,
    ) {
        Ok(GetValue::Int(v)) => v[0],
        other => panic!("{other:?}"),
    };
    // 5 -> 4, 3 -> 4, then 2x2 and 1x1.
    assert_eq!(
        (
            size(&ctx, 0, gl::TEXTURE_WIDTH),
            size(&ctx, 0, gl::TEXTURE_HEIGHT)
        ),
        (4, 4)
    );
    assert_eq!(size(&ctx, 1, gl::TEXTURE_WIDTH), 2);
    assert_eq!(size(&ctx, 2, gl::TEXTURE_WIDTH), 1);
    assert_eq!(size(&ctx, 3, gl::TEXTURE_WIDTH), 0);
    // GLU restored the unpack modes.
    assert_eq!(ctx.unpack.alignment, 1);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
}

#[test]
fn build_errors_as_glu() {
    let mut ctx = Context::new(ContextConfig::new(8, 8));
    let d = [0u8; 64];
    let b2 = |ctx: &mut Context, w, h, f, t| {
        build_2d_mipmaps(ctx, gl::TEXTURE_2D, gl::RGB as i32, w, h, f, t, &d)
    };
    assert_eq!(
        b2(&mut ctx, 0, 4, gl::RGB, gl::UNSIGNED_BYTE),
        GLU_INVALID_VALUE as i32
    );
    assert_eq!(
        b2(&mut ctx, 4, 4, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE),
        GLU_INVALID_ENUM as i32
    );
    assert_eq!(
        b2(&mut ctx, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE_3_3_2),
        GLU_INVALID_OPERATION as i32
    );
    // Levels: base below the image's level, or past the last level.
    let r = build_2d_mipmap_levels(
        &mut ctx,
        gl::TEXTURE_2D,
        gl::RGB as i32,
        4,
        4,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        1,
        0,
        2,
        &d,
    );
    assert_eq!(r, GLU_INVALID_VALUE as i32);
    let r = build_1d_mipmap_levels(
        &mut ctx,
        gl::TEXTURE_1D,
        gl::RGB as i32,
        6,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        0,
        0,
        1,
        &d,
    );
    assert_eq!(r, GLU_INVALID_VALUE as i32);
    let r = build_3d_mipmaps(
        &mut ctx,
        gl::TEXTURE_3D,
        gl::RGB as i32,
        2,
        2,
        2,
        gl::COLOR_INDEX,
        gl::BITMAP,
        &d,
    );
    assert_eq!(r, GLU_INVALID_ENUM as i32);
}

#[test]
fn client_span_counts_skips_and_padding() {
    let st = PixelStore {
        row_length: 7,
        skip_rows: 1,
        skip_pixels: 2,
        alignment: 8,
        ..PixelStore::default()
    };
    // RGB bytes: rows of 21 padded to 24; start 24 + 6; 3 rows: 30 + 2 * 24 + 12.
    assert_eq!(
        client_span(&st, 4, 3, 1, gl::RGB, gl::UNSIGNED_BYTE),
        30 + 48 + 12
    );
}

#[test]
fn missing_images_read_as_zero_and_never_panic() {
    // What the C layer passes for NULL pointers: empty slices.
    let mut ctx = Context::new(ContextConfig::new(8, 8));
    let r = build_2d_mipmaps(
        &mut ctx,
        gl::TEXTURE_2D,
        gl::RGBA as i32,
        5,
        3,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &[],
    );
    assert_eq!(r, 0);
    let r = build_3d_mipmaps(
        &mut ctx,
        gl::TEXTURE_3D,
        gl::RGBA as i32,
        3,
        3,
        3,
        gl::RGBA,
        gl::FLOAT,
        &[],
    );
    assert_eq!(r, 0);
    let r = build_1d_mipmaps(
        &mut ctx,
        gl::TEXTURE_1D,
        gl::RGB as i32,
        7,
        gl::RGB,
        gl::UNSIGNED_SHORT_5_6_5,
        &[],
    );
    assert_eq!(r, 0);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let r = scale_image_with(
        &tight(),
        &tight(),
        gl::RGB,
        3,
        3,
        gl::FLOAT,
        &[],
        5,
        2,
        gl::UNSIGNED_INT_8_8_8_8,
        &mut [],
    );
    assert_eq!(r, GLU_INVALID_OPERATION as i32);
    let r = scale_image_with(
        &tight(),
        &tight(),
        gl::RGBA,
        3,
        3,
        gl::FLOAT,
        &[],
        5,
        2,
        gl::UNSIGNED_INT_8_8_8_8,
        &mut [],
    );
    assert_eq!(r, 0);
}
