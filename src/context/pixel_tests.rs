//! The pixel path through the context: raster position, glBitmap, glDrawPixels,
#![allow(clippy::unusual_byte_groupings, clippy::identity_op)] // bit fields written as the packed types lay them out
//! glCopyPixels, glReadPixels and pixel transfer state, with hand-computed values.

use super::*;
use crate::gl_enums as gl;

/// A 16 x 8 context whose object coordinates are window coordinates (glOrtho(0, 16, 0, 8)).
fn ctx() -> Context {
    let mut c = Context::new(ContextConfig::new(16, 8));
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 16.0, 0.0, 8.0, -1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c
}

fn floats(c: &mut Context, pname: u32) -> Vec<f64> {
    c.get(pname).unwrap().to_doubles()
}

fn px(c: &mut Context, x: u32, y: u32) -> [u8; 4] {
    c.framebuffer().pixel(x, y)
}

/// The rows of the framebuffer as strings, top row first: `#` where red is set.
fn picture(c: &mut Context) -> Vec<String> {
    let fb = c.framebuffer();
    (0..fb.height())
        .rev()
        .map(|y| {
            (0..fb.width())
                .map(|x| if fb.pixel(x, y)[0] > 0 { '#' } else { '.' })
                .collect()
        })
        .collect()
}

#[test]
fn raster_position_is_transformed_and_clipped() {
    let mut c = Context::new(ContextConfig::new(16, 8));
    // Identity matrices: NDC (0, 0, -0.5) is window (8, 4), depth 0.25.
    c.color4f(0.25, 0.5, 0.75, 1.0);
    c.raster_pos(0.0, 0.0, -0.5, 1.0).unwrap();
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_POSITION),
        [8.0, 4.0, 0.25, 1.0]
    );
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [true]
    );
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_DISTANCE), [0.5]);
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_COLOR),
        [0.25, 0.5, 0.75, 1.0]
    );
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.0, 0.0, 0.0, 1.0]
    );
    // w scales: (1, 1, 0, 2) is NDC (0.5, 0.5).
    c.raster_pos(1.0, 1.0, 0.0, 2.0).unwrap();
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_POSITION),
        [12.0, 6.0, 0.5, 2.0]
    );
    // Outside the view volume: invalid, the rest kept.
    c.color4f(1.0, 0.0, 0.0, 1.0);
    c.raster_pos(1.5, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [false]
    );
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_POSITION),
        [12.0, 6.0, 0.5, 2.0]
    );
    // Just inside the edge is valid.
    c.raster_pos(1.0, -1.0, 1.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [true]
    );
    // A user clip plane x >= 0 (eye coordinates).
    c.clip_plane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, 0.0]).unwrap();
    c.enable(gl::CLIP_PLANE0).unwrap();
    c.raster_pos(-0.25, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [false]
    );
    c.raster_pos(0.25, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [true]
    );
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[0], 10.0);
    // Lighting on, no light: emission 0 + ambient 0.2 x global ambient 0.2; diffuse alpha.
    c.enable(gl::LIGHTING).unwrap();
    c.raster_pos(0.25, 0.0, 0.0, 1.0).unwrap();
    let col = floats(&mut c, gl::CURRENT_RASTER_COLOR);
    assert!(
        (col[0] - 0.04).abs() < 1e-6 && (col[2] - 0.04).abs() < 1e-6 && col[3] == 1.0,
        "{col:?}"
    );
    // Between glBegin and glEnd: an error, nothing changes.
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.raster_pos(0.0, 0.0, 0.0, 1.0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.window_pos(0.0, 0.0, 0.0), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[0], 10.0);
}

#[test]
fn window_pos_sets_the_position_directly() {
    let mut c = ctx();
    c.raster_pos(-5.0, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [false]
    );
    c.translate(3.0, 3.0, 0.0).unwrap();
    c.color4f(0.5, 0.5, 0.5, 0.5);
    c.enable(gl::LIGHTING).unwrap();
    c.window_pos(3.5, -2.25, 0.0).unwrap();
    assert_eq!(
        c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools(),
        [true]
    );
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_POSITION),
        [3.5, -2.25, 0.0, 1.0]
    );
    // No lighting: the current color.
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_COLOR), [0.5; 4]);
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_DISTANCE), [0.0]);
    // Depth through glDepthRange; z clamped first.
    c.depth_range(0.2, 0.6).unwrap();
    c.window_pos(0.0, 0.0, 0.5).unwrap();
    assert!((floats(&mut c, gl::CURRENT_RASTER_POSITION)[2] - 0.4).abs() < 1e-6);
    c.window_pos(0.0, 0.0, 7.0).unwrap();
    assert!((floats(&mut c, gl::CURRENT_RASTER_POSITION)[2] - 0.6).abs() < 1e-6);
    // Fog from the fog coordinate: the distance is the current fog coordinate.
    c.fog(gl::FOG_COORD_SRC, &[gl::FOG_COORD as f32]).unwrap();
    c.fog_coord(7.5);
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_DISTANCE), [7.5]);
}

#[test]
fn bitmaps_draw_set_bits_with_the_raster_color_and_move() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1).unwrap();
    c.color4f(1.0, 0.0, 0.0, 1.0);
    c.raster_pos(3.0, 1.0, 0.0, 1.0).unwrap();
    // The raster color was latched: a later glColor does not change the bitmap's.
    c.color4f(0.0, 1.0, 0.0, 1.0);
    // 3 x 2, rows bottom first: "101" then "011"; origin (1, 0): first bit at (2, 1).
    let bits = [0b1010_0000u8, 0b0110_0000];
    c.bitmap(3, 2, 1.0, 0.0, 5.0, 0.5, Some(&bits)).unwrap();
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[..2], [8.0, 1.5]);
    // A NULL bitmap moves too; at (8, 1.5) with origin (0, 0.5): floor gives (8, 1).
    c.bitmap(0, 0, 0.0, 0.0, -1.0, 2.0, None).unwrap();
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[..2], [7.0, 3.5]);
    // LSB first and a pixel-center raster position: floor(7.0 - 0.5) = 6, floor(3.5) = 3.
    c.pixel_store(gl::UNPACK_LSB_FIRST, 1).unwrap();
    c.bitmap(4, 1, 0.5, 0.0, 0.0, 0.0, Some(&[0b0000_1001]))
        .unwrap();
    assert_eq!(
        picture(&mut c),
        [
            "................",
            "................",
            "................",
            "................",
            "......#..#......",
            "...##...........",
            "..#.#...........",
            "................",
        ]
    );
    assert_eq!(px(&mut c, 2, 1), [255, 0, 0, 255]);
    assert_eq!(px(&mut c, 3, 1), [0, 0, 0, 0]);
    // Alignment 4 with 2 rows of 10 bits: 4 bytes per row.
    let mut c = ctx();
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    let bits = [
        0b1000_0000u8,
        0b0100_0000,
        0xFF,
        0xFF,
        0b0000_0001,
        0,
        0xFF,
        0xFF,
    ];
    c.bitmap(10, 2, 0.0, 0.0, 0.0, 0.0, Some(&bits)).unwrap();
    let p = picture(&mut c);
    assert_eq!(p[7], "#........#......");
    assert_eq!(p[6], ".......#........");
    // An invalid raster position: nothing drawn, no move.
    c.raster_pos(-1.0, 0.0, 0.0, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 3.0, 3.0, Some(&[0x80; 4]))
        .unwrap();
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    // Errors change nothing.
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.bitmap(1, 1, 0.0, 0.0, 1.0, 1.0, Some(&[0x80; 4])),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    assert_eq!(
        c.bitmap(-1, 1, 0.0, 0.0, 1.0, 1.0, None),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.bitmap(10, 2, 0.0, 0.0, 1.0, 1.0, Some(&bits[..5])),
        Err(GlError::InvalidValue)
    );
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[..2], [0.0, 0.0]);
}

#[test]
fn bitmaps_go_through_the_fragment_operations() {
    let mut c = ctx();
    c.clear_depth(0.5).unwrap();
    c.clear(gl::DEPTH_BUFFER_BIT).unwrap();
    c.enable(gl::DEPTH_TEST).unwrap();
    // Raster depth 0.25 (z = 0.5 in ortho(-1, 1)) fails LESS against 0.5? No: passes.
    c.raster_pos(1.0, 1.0, 0.5, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80; 4]))
        .unwrap();
    // z = -0.5 is depth 0.75: fails.
    c.raster_pos(3.0, 1.0, -0.5, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80; 4]))
        .unwrap();
    // Scissored out.
    c.scissor(0, 0, 4, 8).unwrap();
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.raster_pos(5.0, 1.0, 0.5, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80; 4]))
        .unwrap();
    assert_eq!(picture(&mut c)[6], ".#..............");
}

/// Reads the framebuffer's RGBA bytes at (x, y) for w x h pixels.
fn read_rgba(c: &mut Context, x: i32, y: i32, w: i32, h: i32) -> Vec<u8> {
    let mut out = vec![0u8; (w * h * 4) as usize];
    c.read_pixels(x, y, w, h, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
        .unwrap();
    out
}

#[test]
fn draw_pixels_zooms_and_flips() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1).unwrap();
    // 2 x 2 luminance: 10 20 / 30 40 (bottom row first).
    let img = [10u8, 20, 30, 40];
    c.raster_pos(1.0, 1.0, 0.0, 1.0).unwrap();
    c.draw_pixels(2, 2, gl::LUMINANCE, gl::UNSIGNED_BYTE, &img)
        .unwrap();
    let got: Vec<u8> = read_rgba(&mut c, 1, 1, 2, 2)
        .chunks(4)
        .map(|p| p[0])
        .collect();
    assert_eq!(got, [10, 20, 30, 40]);
    // Zoom (2, -1) at (8, 4): columns 8..12, rows 3 (first row) and 2.
    c.pixel_zoom(2.0, -1.0).unwrap();
    c.raster_pos(8.0, 4.0, 0.0, 1.0).unwrap();
    c.draw_pixels(2, 2, gl::LUMINANCE, gl::UNSIGNED_BYTE, &img)
        .unwrap();
    let got: Vec<u8> = read_rgba(&mut c, 7, 2, 6, 2)
        .chunks(4)
        .map(|p| p[0])
        .collect();
    assert_eq!(got, [0, 30, 30, 40, 40, 0, 0, 10, 10, 20, 20, 0]);
    assert_eq!(floats(&mut c, gl::ZOOM_X), [2.0]);
    assert_eq!(floats(&mut c, gl::ZOOM_Y), [-1.0]);
    // Zoom 1 at a pixel center (12.5, 5.5): the centers on the lower/left edges count.
    c.pixel_zoom(1.0, 1.0).unwrap();
    c.raster_pos(12.5, 5.5, 0.0, 1.0).unwrap();
    c.draw_pixels(1, 1, gl::RED, gl::UNSIGNED_BYTE, &[200])
        .unwrap();
    assert_eq!(px(&mut c, 12, 5), [200, 0, 0, 255]);
    assert_eq!(px(&mut c, 13, 6), [0, 0, 0, 0]);
}

#[test]
fn draw_pixels_converts_formats_and_applies_transfer() {
    let mut c = ctx();
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    // One 5_6_5 pixel, then one BGRA 4_4_4_4_REV pixel (B in the low nibble).
    c.draw_pixels(
        1,
        1,
        gl::RGB,
        gl::UNSIGNED_SHORT_5_6_5,
        &(31u16 << 11 | 1 << 5 | 31).to_ne_bytes(),
    )
    .unwrap();
    assert_eq!(px(&mut c, 0, 0), [255, 4, 255, 255]);
    c.raster_pos(1.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(
        1,
        1,
        gl::BGRA,
        gl::UNSIGNED_SHORT_4_4_4_4_REV,
        &0xF30Fu16.to_ne_bytes(),
    )
    .unwrap();
    // B 0xF, G 0, R 3, A 0xF from the low nibble up.
    assert_eq!(px(&mut c, 1, 0), [51, 0, 255, 255]);
    // Scale and bias: red * 0.5 + 0.25.
    c.pixel_transfer(gl::RED_SCALE, 0.5).unwrap();
    c.pixel_transfer(gl::RED_BIAS, 0.25).unwrap();
    c.raster_pos(2.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(
        1,
        1,
        gl::RGBA,
        gl::FLOAT,
        &[1.0f32, 0.0, 0.0, 1.0].map(f32::to_ne_bytes).concat(),
    )
    .unwrap();
    assert_eq!(px(&mut c, 2, 0)[0], 191);
    // A map: G_TO_G inverts (2 entries), with MAP_COLOR.
    c.pixel_transfer(gl::RED_SCALE, 1.0).unwrap();
    c.pixel_transfer(gl::RED_BIAS, 0.0).unwrap();
    c.pixel_map(gl::PIXEL_MAP_G_TO_G, MapType::Float, &[1.0, 0.0])
        .unwrap();
    c.pixel_transfer(gl::MAP_COLOR, 1.0).unwrap();
    c.raster_pos(3.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[0, 0, 0])
        .unwrap();
    // (The other maps are still the initial one entry, 0: alpha becomes 0 too.)
    assert_eq!(px(&mut c, 3, 0), [0, 255, 0, 0]);
    // COLOR_INDEX through I_TO_R (4 entries) in an RGBA context.
    c.pixel_transfer(gl::MAP_COLOR, 0.0).unwrap();
    c.pixel_map(
        gl::PIXEL_MAP_I_TO_R,
        MapType::UShort,
        &[0.0, 65535.0, 0.0, 0.0],
    )
    .unwrap();
    c.pixel_map(gl::PIXEL_MAP_I_TO_A, MapType::Float, &[1.0])
        .unwrap();
    c.raster_pos(4.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &[5])
        .unwrap();
    assert_eq!(px(&mut c, 4, 0), [255, 0, 0, 255]);
}

#[test]
fn draw_pixels_depth_and_fragment_operations() {
    let mut c = ctx();
    c.enable(gl::DEPTH_TEST).unwrap();
    c.clear(gl::DEPTH_BUFFER_BIT).unwrap();
    // Depth rectangle: depths 0.25, 0.75 with the raster color.
    c.color4f(0.0, 0.0, 1.0, 1.0);
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    let d = [0.25f32, 0.75].map(f32::to_ne_bytes).concat();
    c.draw_pixels(2, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &d)
        .unwrap();
    assert_eq!(px(&mut c, 0, 0), [0, 0, 255, 255]);
    let mut out = [0u8; 8];
    c.read_pixels(0, 0, 2, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut out)
        .unwrap();
    let z: Vec<f32> = out
        .chunks(4)
        .map(|b| f32::from_ne_bytes(b.try_into().unwrap()))
        .collect();
    assert!(
        (z[0] - 0.25).abs() < 1e-6 && (z[1] - 0.75).abs() < 1e-6,
        "{z:?}"
    );
    // A color rectangle at raster depth 0.5 passes over 0.75 only.
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(2, 1, gl::RED, gl::UNSIGNED_BYTE, &[255, 255, 0, 0])
        .unwrap();
    assert_eq!(px(&mut c, 0, 0), [0, 0, 255, 255]);
    assert_eq!(px(&mut c, 1, 0), [255, 0, 0, 255]);
    // Alpha test rejects alpha 0.
    c.enable(gl::ALPHA_TEST).unwrap();
    c.alpha_func(gl::GREATER, 0.5).unwrap();
    c.disable(gl::DEPTH_TEST).unwrap();
    c.raster_pos(5.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(
        2,
        1,
        gl::LUMINANCE_ALPHA,
        gl::UNSIGNED_BYTE,
        &[255, 0, 255, 255],
    )
    .unwrap();
    assert_eq!(px(&mut c, 5, 0), [0, 0, 0, 0]);
    assert_eq!(px(&mut c, 6, 0), [255, 255, 255, 255]);
}

#[test]
fn draw_pixels_errors_change_nothing() {
    let mut c = ctx();
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    let img = [255u8; 64];
    assert_eq!(
        c.draw_pixels(1, 1, gl::TEXTURE_2D, gl::UNSIGNED_BYTE, &img),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.draw_pixels(1, 1, gl::RGB, gl::BITMAP, &img),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_SHORT_5_6_5, &img),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.draw_pixels(-1, 1, gl::RGB, gl::UNSIGNED_BYTE, &img),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &img[..10]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &img),
        Err(GlError::InvalidOperation)
    );
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &img),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.copy_pixels(0, 0, 1, 1, gl::COLOR),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    assert_eq!(
        c.copy_pixels(0, 0, 1, 1, gl::RGB),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.copy_pixels(0, 0, -1, 1, gl::COLOR),
        Err(GlError::InvalidValue)
    );
    let mut nodepth = Context::new(ContextConfig {
        depth: false,
        ..ContextConfig::new(4, 4)
    });
    assert_eq!(
        nodepth.draw_pixels(1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &img),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        nodepth.copy_pixels(0, 0, 1, 1, gl::DEPTH),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(picture(&mut c)[7], "................");
    // At an invalid raster position the errors are still raised, nothing is drawn.
    c.raster_pos(-2.0, 0.0, 0.0, 1.0).unwrap();
    assert_eq!(
        c.draw_pixels(-1, 1, gl::RGB, gl::UNSIGNED_BYTE, &img),
        Err(GlError::InvalidValue)
    );
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &img)
        .unwrap();
    assert_eq!(picture(&mut c)[7], "................");
}

#[test]
fn copy_pixels_reads_first_so_overlap_works() {
    let mut c = ctx();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1).unwrap();
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    c.draw_pixels(4, 1, gl::RED, gl::UNSIGNED_BYTE, &[10, 20, 30, 40])
        .unwrap();
    // Copy columns 0..4 to 1..5: overlapping.
    c.raster_pos(1.0, 0.0, 0.0, 1.0).unwrap();
    c.copy_pixels(0, 0, 4, 1, gl::COLOR).unwrap();
    let got: Vec<u8> = read_rgba(&mut c, 0, 0, 5, 1)
        .chunks(4)
        .map(|p| p[0])
        .collect();
    assert_eq!(got, [10, 10, 20, 30, 40]);
    // Zoomed by 2 upwards, with a scale on red.
    c.pixel_zoom(2.0, 2.0).unwrap();
    c.pixel_transfer(gl::RED_SCALE, 2.0).unwrap();
    c.raster_pos(8.0, 2.0, 0.0, 1.0).unwrap();
    c.copy_pixels(1, 0, 2, 1, gl::COLOR).unwrap();
    // (glReadPixels would apply the scale again.)
    c.pixel_transfer(gl::RED_SCALE, 1.0).unwrap();
    let got: Vec<u8> = read_rgba(&mut c, 8, 2, 4, 2)
        .chunks(4)
        .map(|p| p[0])
        .collect();
    assert_eq!(got, [20, 20, 40, 40, 20, 20, 40, 40]);
    // A source partly outside the framebuffer: only the part inside is copied, where it
    // would have gone.
    c.pixel_zoom(1.0, 1.0).unwrap();
    c.raster_pos(4.0, 6.0, 0.0, 1.0).unwrap();
    c.copy_pixels(-2, 0, 4, 1, gl::COLOR).unwrap();
    let got: Vec<u8> = read_rgba(&mut c, 4, 6, 4, 1)
        .chunks(4)
        .map(|p| p[0])
        .collect();
    assert_eq!(got, [0, 0, 10, 10]);
    // Depth copies.
    c.enable(gl::DEPTH_TEST).unwrap();
    c.depth_func(gl::ALWAYS).unwrap();
    c.raster_pos(0.0, 7.0, 0.0, 1.0).unwrap();
    c.draw_pixels(
        1,
        1,
        gl::DEPTH_COMPONENT,
        gl::FLOAT,
        &0.125f32.to_ne_bytes(),
    )
    .unwrap();
    c.raster_pos(3.0, 7.0, 0.0, 1.0).unwrap();
    c.copy_pixels(0, 7, 1, 1, gl::DEPTH).unwrap();
    let mut d = [0u8; 4];
    c.read_pixels(3, 7, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut d)
        .unwrap();
    assert!((f32::from_ne_bytes(d) - 0.125).abs() < 1e-6);
}

#[test]
fn read_pixels_every_type_of_a_drawn_pattern() {
    let mut c = ctx();
    c.raster_pos(0.0, 0.0, 0.0, 1.0).unwrap();
    // Two pixels: (255, 51, 0, 102) and (0, 255, 102, 255).
    c.draw_pixels(
        2,
        1,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        &[255, 51, 0, 102, 0, 255, 102, 255],
    )
    .unwrap();
    c.pixel_store(gl::PACK_ALIGNMENT, 1).unwrap();
    let read = |c: &mut Context, format, ty| {
        let n = c.read_pixels_size(2, 1, format, ty).unwrap();
        let mut out = vec![0u8; n];
        c.read_pixels(0, 0, 2, 1, format, ty, &mut out).unwrap();
        out
    };
    assert_eq!(
        read(&mut c, gl::BGRA, gl::UNSIGNED_BYTE),
        [0, 51, 255, 102, 102, 255, 0, 255]
    );
    assert_eq!(
        read(&mut c, gl::BGR, gl::UNSIGNED_BYTE),
        [0, 51, 255, 102, 255, 0]
    );
    assert_eq!(read(&mut c, gl::GREEN, gl::UNSIGNED_BYTE), [51, 255]);
    assert_eq!(read(&mut c, gl::ALPHA, gl::UNSIGNED_BYTE), [102, 255]);
    assert_eq!(
        read(&mut c, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE),
        [255, 102, 255, 255]
    );
    assert_eq!(read(&mut c, gl::RED, gl::BYTE), [127, 0]);
    assert_eq!(
        read(&mut c, gl::GREEN, gl::UNSIGNED_SHORT),
        [13107u16, 65535].map(u16::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::BLUE, gl::SHORT),
        [0i16, 13107].map(i16::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::RED, gl::UNSIGNED_INT),
        [u32::MAX, 0].map(u32::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::RED, gl::INT),
        [i32::MAX, 0].map(i32::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::GREEN, gl::FLOAT),
        [0.2f32, 1.0].map(f32::to_ne_bytes).concat()
    );
    // Packed: 3_3_2 of (1, 0.2, 0) = 7, 1, 0; (0, 1, 0.4) = 0, 7, 1.
    assert_eq!(
        read(&mut c, gl::RGB, gl::UNSIGNED_BYTE_3_3_2),
        [0b111_001_00, 0b000_111_01]
    );
    assert_eq!(
        read(&mut c, gl::RGB, gl::UNSIGNED_SHORT_5_6_5),
        [31u16 << 11 | 13 << 5, 63 << 5 | 12]
            .map(u16::to_ne_bytes)
            .concat()
    );
    assert_eq!(
        read(&mut c, gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4),
        [0xF306u16, 0x0F6F].map(u16::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::BGRA, gl::UNSIGNED_SHORT_1_5_5_5_REV),
        [31u16 << 10 | 6 << 5, 1 << 15 | 31 << 5 | 12]
            .map(u16::to_ne_bytes)
            .concat()
    );
    assert_eq!(
        read(&mut c, gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV),
        [0x66FF_3300u32, 0xFF00_FF66].map(u32::to_ne_bytes).concat()
    );
    assert_eq!(
        read(&mut c, gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV),
        [
            1023u32 | 205 << 10 | 1 << 30,
            1023 << 10 | 409 << 20 | 3 << 30
        ]
        .map(u32::to_ne_bytes)
        .concat()
    );
    // Byte swapping.
    c.pixel_store(gl::PACK_SWAP_BYTES, 1).unwrap();
    assert_eq!(
        read(&mut c, gl::GREEN, gl::UNSIGNED_SHORT),
        [13107u16.swap_bytes(), 65535]
            .map(u16::to_ne_bytes)
            .concat()
    );
    c.pixel_store(gl::PACK_SWAP_BYTES, 0).unwrap();
    // Transfer on the way out: green scale 0.5.
    c.pixel_transfer(gl::GREEN_SCALE, 0.5).unwrap();
    assert_eq!(read(&mut c, gl::GREEN, gl::UNSIGNED_BYTE), [26, 128]);
    c.pixel_transfer(gl::GREEN_SCALE, 1.0).unwrap();
    // Errors.
    let mut out = [0u8; 64];
    assert_eq!(
        c.read_pixels(0, 0, 1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &mut out),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_SHORT_5_6_5, &mut out),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::BITMAP, &mut out),
        Err(GlError::InvalidEnum)
    );
    // Partly outside: the bytes for outside pixels are left alone; skips apply.
    c.pixel_store(gl::PACK_SKIP_PIXELS, 1).unwrap();
    let mut out = [9u8; 4 * 4];
    c.read_pixels(-2, 0, 3, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out)
        .unwrap();
    assert_eq!(out, [9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 255, 51, 0, 102]);
}

#[test]
fn read_buffer_selects_the_plane_read_and_copied() {
    let mut c = ctx();
    c.clear_color(1.0, 0.0, 0.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.swap_buffers();
    c.read_buffer(gl::FRONT).unwrap();
    c.clear_color(0.0, 1.0, 0.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    assert_eq!(read_rgba(&mut c, 0, 0, 1, 1), [255, 0, 0, 255]);
    c.raster_pos(4.0, 4.0, 0.0, 1.0).unwrap();
    c.copy_pixels(0, 0, 1, 1, gl::COLOR).unwrap();
    c.read_buffer(gl::BACK).unwrap();
    assert_eq!(read_rgba(&mut c, 4, 4, 1, 1), [255, 0, 0, 255]);
    assert_eq!(read_rgba(&mut c, 3, 4, 1, 1), [0, 255, 0, 255]);
}

#[test]
fn pixel_transfer_and_map_state() {
    let mut c = ctx();
    assert_eq!(c.get(gl::RED_SCALE).unwrap().to_doubles(), [1.0]);
    assert_eq!(c.get(gl::PIXEL_MAP_I_TO_R_SIZE).unwrap().to_ints(), [1]);
    assert_eq!(c.get(gl::MAX_PIXEL_MAP_TABLE).unwrap().to_ints(), [256]);
    c.pixel_transfer(gl::DEPTH_BIAS, 0.5).unwrap();
    c.pixel_transfer(gl::INDEX_SHIFT, -2.0).unwrap();
    c.pixel_transfer(gl::MAP_STENCIL, 1.0).unwrap();
    assert_eq!(c.get(gl::DEPTH_BIAS).unwrap().to_doubles(), [0.5]);
    assert_eq!(c.get(gl::INDEX_SHIFT).unwrap().to_ints(), [-2]);
    assert_eq!(c.get(gl::MAP_STENCIL).unwrap().to_bools(), [true]);
    assert_eq!(c.pixel_transfer(gl::ZOOM_X, 1.0), Err(GlError::InvalidEnum));
    // Sizes: powers of two for the maps indexed by index; any for the color ones.
    assert_eq!(
        c.pixel_map(gl::PIXEL_MAP_I_TO_R, MapType::Float, &[0.0; 3]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.pixel_map(gl::PIXEL_MAP_S_TO_S, MapType::Float, &[0.0; 6]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::Float, &[]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::Float, &[0.0; 257]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.pixel_map(gl::RED_SCALE, MapType::Float, &[0.0]),
        Err(GlError::InvalidEnum)
    );
    c.pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::Float, &[0.0, 2.0, 0.5])
        .unwrap();
    assert_eq!(c.get(gl::PIXEL_MAP_R_TO_R_SIZE).unwrap().to_ints(), [3]);
    // Color values clamped; as uint and ushort, mapped onto the type's range.
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::Float),
        Ok(vec![0.0, 1.0, 0.5])
    );
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::UShort),
        Ok(vec![0.0, 65535.0, 32768.0])
    );
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::UInt),
        Ok(vec![0.0, 4294967295.0, 2147483648.0])
    );
    // Index maps keep their values.
    c.pixel_map(gl::PIXEL_MAP_I_TO_I, MapType::UInt, &[3.0, 70000.0])
        .unwrap();
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_I_TO_I, MapType::Float),
        Ok(vec![3.0, 70000.0])
    );
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_I_TO_I, MapType::UShort),
        Ok(vec![3.0, 65535.0])
    );
    c.pixel_map(gl::PIXEL_MAP_I_TO_G, MapType::UInt, &[4294967295.0])
        .unwrap();
    assert_eq!(
        c.get_pixel_map(gl::PIXEL_MAP_I_TO_G, MapType::Float),
        Ok(vec![1.0])
    );
}

/// Binds to texture unit `unit` a 2 x 2 RGBA texture (texels bottom row first), GL_NEAREST,
/// enabled, with environment `mode`.
fn texture_2x2(c: &mut Context, unit: u32, texels: [[u8; 4]; 4], mode: u32) {
    c.active_texture(gl::TEXTURE0 + unit).unwrap();
    let name = c.gen_textures(1).unwrap()[0];
    c.bind_texture(gl::TEXTURE_2D, name).unwrap();
    let data: Vec<u8> = texels.concat();
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        [2, 2, 1],
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&data),
    )
    .unwrap();
    for p in [gl::TEXTURE_MIN_FILTER, gl::TEXTURE_MAG_FILTER] {
        c.tex_parameter(gl::TEXTURE_2D, p, &[gl::NEAREST as f32])
            .unwrap();
    }
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[mode as f32])
        .unwrap();
    c.enable(gl::TEXTURE_2D).unwrap();
    c.active_texture(gl::TEXTURE0).unwrap();
}

const TEXELS: [[u8; 4]; 4] = [
    [255, 0, 0, 255],     // (0, 0)
    [0, 255, 0, 255],     // (1, 0)
    [0, 0, 255, 255],     // (0, 1)
    [255, 255, 255, 128], // (1, 1)
];

/// glBitmap fragments take the raster position's texture coordinates (GL 1.5 section
/// 3.7), latched at glRasterPos: a later glTexCoord changes nothing; through the texture
/// matrix as a vertex's.
#[test]
fn textured_bitmaps_take_the_raster_texture_coordinates() {
    let mut c = ctx();
    texture_2x2(&mut c, 0, TEXELS, gl::MODULATE);
    c.color4f(1.0, 0.5, 1.0, 1.0);
    c.tex_coord4f(0.75, 0.25, 0.0, 1.0); // texel (1, 0): green
    c.raster_pos(2.0, 2.0, 0.0, 1.0).unwrap();
    c.tex_coord4f(0.25, 0.25, 0.0, 1.0); // not the raster position's
    c.bitmap(2, 1, 0.0, 0.0, 3.0, 0.0, Some(&[0xC0])).unwrap();
    // Green modulated by the raster color (1, 0.5, 1): (0, 128, 0).
    assert_eq!(px(&mut c, 2, 2), [0, 128, 0, 255]);
    assert_eq!(px(&mut c, 3, 2), [0, 128, 0, 255]);
    // The moved raster position keeps its texture coordinates.
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 5, 2), [0, 128, 0, 255]);
    // The texture matrix scales s by 0.5 at glRasterPos: (0.75, 0.75) -> (0.375, 0.75),
    // texel (0, 1): blue; REPLACE ignores the raster color.
    c.matrix_mode(gl::TEXTURE).unwrap();
    c.scale(0.5, 1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::REPLACE as f32])
        .unwrap();
    c.tex_coord4f(0.75, 0.75, 0.0, 1.0);
    c.raster_pos(8.0, 4.0, 0.0, 1.0).unwrap();
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.375, 0.75, 0.0, 1.0]
    );
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 8, 4), [0, 0, 255, 255]);
    // Texturing off: the raster color.
    c.disable(gl::TEXTURE_2D).unwrap();
    c.raster_pos(10.0, 4.0, 0.0, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 10, 4), [255, 128, 255, 255]);
}

/// Every texture unit takes its own raster texture coordinates (glMultiTexCoord before
/// glRasterPos), on glDrawPixels fragments; GL_CURRENT_RASTER_TEXTURE_COORDS answers for
/// the active unit.
#[test]
fn textured_draw_pixels_use_every_units_raster_coordinates() {
    let mut c = ctx();
    texture_2x2(&mut c, 0, TEXELS, gl::MODULATE);
    // Unit 1: a grey level per texel, modulating.
    let greys = [
        [64, 64, 64, 255],
        [128, 128, 128, 255],
        [192, 192, 192, 255],
        [255; 4],
    ];
    texture_2x2(&mut c, 1, greys, gl::MODULATE);
    c.multi_tex_coord4f(gl::TEXTURE0, 0.25, 0.75, 0.0, 1.0)
        .unwrap(); // blue
    c.multi_tex_coord4f(gl::TEXTURE1, 0.75, 0.25, 0.0, 1.0)
        .unwrap(); // 128
    c.raster_pos(1.0, 1.0, 0.0, 1.0).unwrap();
    c.active_texture(gl::TEXTURE1).unwrap();
    assert_eq!(
        floats(&mut c, gl::CURRENT_RASTER_TEXTURE_COORDS),
        [0.75, 0.25, 0.0, 1.0]
    );
    c.active_texture(gl::TEXTURE0).unwrap();
    // Two pixels (200, 100, 255) and (255, 255, 255): times blue, times 128/255.
    c.draw_pixels(
        2,
        1,
        gl::RGB,
        gl::UNSIGNED_BYTE,
        &[200, 100, 255, 255, 255, 255, 0, 0],
    )
    .unwrap();
    assert_eq!(px(&mut c, 1, 1), [0, 0, 128, 255]);
    assert_eq!(px(&mut c, 2, 1), [0, 0, 128, 255]);
    // Unit 0 GL_REPLACE, unit 1 GL_ADD of 128: (0, 0, 255) + 128.
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::REPLACE as f32])
        .unwrap();
    c.active_texture(gl::TEXTURE1).unwrap();
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::ADD as f32])
        .unwrap();
    c.active_texture(gl::TEXTURE0).unwrap();
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[10, 20, 30, 0])
        .unwrap();
    assert_eq!(px(&mut c, 1, 1), [128, 128, 255, 255]);
}

/// glCopyPixels color fragments are textured too (GL 1.5 section 4.3.3: they are
/// processed as glDrawPixels' are), and depth rectangles textured from the raster color.
#[test]
fn textured_copy_pixels_and_depth_rectangles() {
    let mut c = ctx();
    c.clear_color(0.0, 0.0, 0.0, 0.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
        .unwrap();
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[200, 100, 50, 0])
        .unwrap();
    texture_2x2(&mut c, 0, TEXELS, gl::MODULATE);
    c.tex_coord4f(0.75, 0.75, 0.0, 1.0); // (255, 255, 255, 128)
    c.window_pos(4.0, 0.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 1, 1, gl::COLOR).unwrap();
    assert_eq!(px(&mut c, 4, 0), [200, 100, 50, 128]);
    c.tex_coord4f(0.75, 0.25, 0.0, 1.0); // green
    c.window_pos(5.0, 0.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 1, 1, gl::COLOR).unwrap();
    assert_eq!(px(&mut c, 5, 0), [0, 100, 0, 255]);
    // A depth rectangle: the raster color (1, 0.5, 0.5) times green.
    c.color3f(1.0, 0.5, 0.5);
    c.window_pos(6.0, 0.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &0.5f32.to_ne_bytes())
        .unwrap();
    assert_eq!(px(&mut c, 6, 0), [0, 128, 0, 255]);
}

/// After texturing: the color sum adds the raster secondary color, then fog blends with
/// the raster distance as the fog coordinate (GL 1.5 sections 3.9, 3.10).
#[test]
fn textured_pixels_take_the_color_sum_and_fog() {
    let mut c = ctx();
    texture_2x2(&mut c, 0, TEXELS, gl::MODULATE);
    c.enable(gl::COLOR_SUM).unwrap();
    c.secondary_color3f(0.0, 0.0, 0.5);
    c.tex_coord4f(0.25, 0.25, 0.0, 1.0); // red
    c.raster_pos(1.0, 1.0, 0.0, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 1, 1), [255, 0, 128, 255]);
    c.disable(gl::COLOR_SUM).unwrap();
    // Linear fog from 0 to 4, glFogCoord 1: a quarter fog color (0, 0, 1) on red.
    c.enable(gl::FOG).unwrap();
    c.fog(gl::FOG_MODE, &[gl::LINEAR as f32]).unwrap();
    c.fog(gl::FOG_START, &[0.0]).unwrap();
    c.fog(gl::FOG_END, &[4.0]).unwrap();
    c.fog(gl::FOG_COLOR, &[0.0, 0.0, 1.0, 1.0]).unwrap();
    c.fog(gl::FOG_COORDINATE_SOURCE, &[gl::FOG_COORDINATE as f32])
        .unwrap();
    c.fog_coord(1.0);
    c.raster_pos(3.0, 1.0, 0.0, 1.0).unwrap();
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[255, 255, 255, 0])
        .unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    // f = (4 - 1) / 4: 0.75 * 255 = 191.25, 0.25 * 255 = 63.75.
    assert_eq!(px(&mut c, 3, 1), [191, 0, 64, 255]);
    c.window_pos(4.0, 1.0, 0.0).unwrap(); // keeps the fog coordinate as the distance
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 4, 1), [191, 0, 64, 255]);
}

/// The raster texture coordinates are the same for every fragment, so the derivatives are
/// 0 and lambda is minus infinity, clamped to GL_TEXTURE_MIN_LOD (section 3.8.8): the
/// magnification filter, or the level MIN_LOD picks, whatever the LOD bias.
#[test]
fn textured_pixels_take_the_minimum_level_of_detail() {
    let mut c = ctx();
    let name = c.gen_textures(1).unwrap()[0];
    c.bind_texture(gl::TEXTURE_2D, name).unwrap();
    // Level 0 red (2 x 2), level 1 green (1 x 1).
    let red = [255u8, 0, 0, 255].repeat(4);
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        [2, 2, 1],
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&red),
    )
    .unwrap();
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        1,
        gl::RGBA as i32,
        [1, 1, 1],
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&[0, 255, 0, 255]),
    )
    .unwrap();
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        &[gl::NEAREST_MIPMAP_NEAREST as f32],
    )
    .unwrap();
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MAG_FILTER,
        &[gl::NEAREST as f32],
    )
    .unwrap();
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::REPLACE as f32])
        .unwrap();
    c.enable(gl::TEXTURE_2D).unwrap();
    // A bias of 3 does not make minus infinity a minification.
    c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, &[3.0])
        .unwrap();
    c.raster_pos(1.0, 1.0, 0.0, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    assert_eq!(px(&mut c, 1, 1), [255, 0, 0, 255]);
    // MIN_LOD 1: lambda 1, level 1.
    c.tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, &[1.0])
        .unwrap();
    c.raster_pos(2.0, 1.0, 0.0, 1.0).unwrap();
    c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80])).unwrap();
    c.draw_pixels(1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[9, 9, 9, 0])
        .unwrap();
    assert_eq!(px(&mut c, 2, 1), [0, 255, 0, 255]);
}
