//! Front and back color buffers (GL 1.5 section 4.2.1, glDrawBuffer; 4.3.2, glReadBuffer;
//! table 4.4), with exact pixels, through the Rust API.

use super::*;
use crate::gl_enums as gl;

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];
const BLUE: [u8; 4] = [0, 0, 255, 255];
const BLACK: [u8; 4] = [0, 0, 0, 0];

fn double(threads: usize) -> Context {
    let mut c = Context::new(ContextConfig::new(130, 70));
    c.set_threads(threads);
    c
}

fn single() -> Context {
    let mut cfg = ContextConfig::new(16, 8);
    cfg.double_buffered = false;
    Context::new(cfg)
}

/// The pixel (x, y) of the read buffer, through glReadPixels.
fn read(c: &mut Context, buffer: u32, x: i32, y: i32) -> [u8; 4] {
    c.read_buffer(buffer).unwrap();
    let mut p = [0u8; 4];
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut p)
        .unwrap();
    p
}

fn clear(c: &mut Context, rgba: [f32; 4]) {
    c.clear_color(rgba[0], rgba[1], rgba[2], rgba[3]).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
}

/// A quad over window pixels [x0, x1) x [y0, y1) at depth z (window depth (z + 1) / 2),
/// with an identity modelview and a projection mapping the window 1:1.
fn quad(c: &mut Context, [x0, y0, x1, y1]: [f32; 4], z: f32, rgb: [f32; 3]) {
    c.color3f(rgb[0], rgb[1], rgb[2]);
    c.begin(gl::QUADS).unwrap();
    c.vertex3f(x0, y0, z);
    c.vertex3f(x1, y0, z);
    c.vertex3f(x1, y1, z);
    c.vertex3f(x0, y1, z);
    c.end().unwrap();
}

fn pixel_projection(c: &mut Context) {
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.load_identity().unwrap();
    c.ortho(0.0, 130.0, 0.0, 70.0, 1.0, -1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
}

#[test]
fn back_then_front_after_a_swap() {
    for threads in [1, 3] {
        let mut c = double(threads);
        assert_eq!(
            c.get(gl::DRAW_BUFFER).unwrap().to_ints(),
            vec![gl::BACK as i32]
        );
        assert_eq!(
            c.get(gl::READ_BUFFER).unwrap().to_ints(),
            vec![gl::BACK as i32]
        );
        clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
        // Before any swap the front is black (as Mesa's is).
        assert_eq!(read(&mut c, gl::FRONT, 5, 5), BLACK);
        assert_eq!(read(&mut c, gl::BACK, 5, 5), RED);
        c.swap_buffers();
        // The shown frame is the back as of the swap; the back keeps its content.
        assert_eq!(read(&mut c, gl::FRONT, 5, 5), RED);
        assert_eq!(read(&mut c, gl::BACK, 5, 5), RED);
        c.draw_buffer(gl::FRONT).unwrap();
        pixel_projection(&mut c);
        quad(&mut c, [0.0, 0.0, 64.0, 70.0], 0.0, [0.0, 1.0, 0.0]);
        assert_eq!(read(&mut c, gl::FRONT, 5, 5), GREEN);
        assert_eq!(read(&mut c, gl::FRONT, 100, 5), RED);
        assert_eq!(
            read(&mut c, gl::BACK, 5, 5),
            RED,
            "drawing into the front only"
        );
        // The window shows the front at once; a swap then shows the back again.
        let mut shown = Vec::new();
        c.front_frame()
            .expect("a front plane")
            .to_xrgb_top_down(&mut shown);
        assert_eq!(shown[130 * 69 + 5], 0x00FF00);
        assert_eq!(shown[130 * 69 + 100], 0xFF0000);
        c.draw_buffer(gl::BACK).unwrap();
        clear(&mut c, [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(
            read(&mut c, gl::FRONT, 5, 5),
            GREEN,
            "the front until the swap"
        );
        c.swap_buffers();
        assert_eq!(read(&mut c, gl::FRONT, 5, 5), BLUE);
        assert_eq!(read(&mut c, gl::BACK, 5, 5), BLUE);
        c.shown_frame().to_xrgb_top_down(&mut shown);
        assert_eq!(shown[5], 0x0000FF);
    }
}

#[test]
fn front_selected_after_drawing_since_the_swap_is_the_back_of_that_moment() {
    let mut c = double(1);
    clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
    c.swap_buffers();
    clear(&mut c, [0.0, 0.0, 1.0, 1.0]);
    // The front was red; it is made now from the back (blue), and says so.
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), BLUE);
    assert!(c.front_is_approximate());
    // The window system's shown frame, when it keeps one, replaces it.
    c.set_front(&vec![0x00FF0000; 130 * 70]);
    assert!(!c.front_is_approximate());
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), RED);
    c.swap_buffers();
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), BLUE);
    assert!(!c.front_is_approximate());
}

#[test]
fn a_swap_copies_only_for_contexts_using_the_front() {
    let mut c = double(1);
    clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
    c.swap_buffers();
    assert!(c.front_frame().is_none(), "no front plane without GL_FRONT");
    c.read_buffer(gl::FRONT).unwrap();
    assert!(c.front_frame().is_some());
    c.swap_buffers();
    assert!(c.front_frame().is_some(), "kept while selected");
    c.read_buffer(gl::BACK).unwrap();
    c.swap_buffers();
    assert!(
        c.front_frame().is_none(),
        "given up at a swap once unselected"
    );
    // ...and made again, exactly, when nothing was drawn since that swap.
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), RED);
    assert!(!c.front_is_approximate());
}

#[test]
fn front_and_back_writes_both_with_one_depth_test() {
    for threads in [1, 2] {
        let mut c = double(threads);
        pixel_projection(&mut c);
        c.enable(gl::DEPTH_TEST).unwrap();
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
            .unwrap();
        // Near red in the back, far green in the front.
        quad(&mut c, [0.0, 0.0, 40.0, 70.0], -0.5, [1.0, 0.0, 0.0]);
        c.draw_buffer(gl::FRONT).unwrap();
        quad(&mut c, [40.0, 0.0, 80.0, 70.0], 0.5, [0.0, 1.0, 0.0]);
        // Blue in the middle depth over everything: hidden behind the red (both buffers:
        // one depth buffer), in front of the green and of the cleared depth.
        c.draw_buffer(gl::FRONT_AND_BACK).unwrap();
        quad(&mut c, [0.0, 0.0, 130.0, 70.0], 0.0, [0.0, 0.0, 1.0]);
        let fb = c.framebuffer();
        assert!((fb.depth_at(20, 5).unwrap() - 0.25).abs() < 1e-6);
        assert!((fb.depth_at(60, 5).unwrap() - 0.5).abs() < 1e-6);
        assert_eq!(read(&mut c, gl::BACK, 20, 5), RED);
        assert_eq!(read(&mut c, gl::FRONT, 20, 5), BLACK);
        assert_eq!(read(&mut c, gl::BACK, 60, 5), BLUE);
        assert_eq!(read(&mut c, gl::FRONT, 60, 5), BLUE);
        assert_eq!(read(&mut c, gl::BACK, 100, 5), BLUE);
        assert_eq!(read(&mut c, gl::FRONT, 100, 5), BLUE);
        // GL_LEFT is the front left and back left buffers: both.
        c.draw_buffer(gl::LEFT).unwrap();
        c.depth_func(gl::ALWAYS).unwrap();
        quad(&mut c, [0.0, 0.0, 10.0, 10.0], 0.0, [0.0, 1.0, 0.0]);
        assert_eq!(read(&mut c, gl::BACK, 5, 5), GREEN);
        assert_eq!(read(&mut c, gl::FRONT, 5, 5), GREEN);
        // Lines and points too.
        c.begin(gl::POINTS).unwrap();
        c.color3f(1.0, 0.0, 0.0);
        c.vertex3f(120.5, 60.5, 0.0);
        c.end().unwrap();
        assert_eq!(read(&mut c, gl::BACK, 120, 60), RED);
        assert_eq!(read(&mut c, gl::FRONT, 120, 60), RED);
    }
}

#[test]
fn clear_honours_the_draw_buffer() {
    let mut c = double(1);
    c.enable(gl::DEPTH_TEST).unwrap();
    c.draw_buffer(gl::FRONT_AND_BACK).unwrap();
    clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, gl::BACK, 1, 1), RED);
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), RED);
    c.draw_buffer(gl::FRONT).unwrap();
    clear(&mut c, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, gl::BACK, 1, 1), RED);
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), GREEN);
    c.draw_buffer(gl::BACK).unwrap();
    // Scissored: the partial path, not the deferred one.
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(0, 0, 10, 10).unwrap();
    clear(&mut c, [0.0, 0.0, 1.0, 1.0]);
    assert_eq!(read(&mut c, gl::BACK, 1, 1), BLUE);
    assert_eq!(read(&mut c, gl::BACK, 20, 20), RED);
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), GREEN);
    c.draw_buffer(gl::FRONT_AND_BACK).unwrap();
    clear(&mut c, [1.0, 1.0, 1.0, 1.0]);
    assert_eq!(read(&mut c, gl::BACK, 1, 1), [255; 4]);
    assert_eq!(read(&mut c, gl::FRONT, 1, 1), [255; 4]);
    assert_eq!(read(&mut c, gl::FRONT, 20, 20), GREEN);
    c.disable(gl::SCISSOR_TEST).unwrap();
    // GL_NONE: no color cleared; depth still is.
    c.draw_buffer(gl::NONE).unwrap();
    c.clear_depth(0.25).unwrap();
    c.clear_color(0.0, 0.0, 0.0, 0.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
        .unwrap();
    assert_eq!(read(&mut c, gl::BACK, 20, 20), RED);
    assert_eq!(read(&mut c, gl::FRONT, 20, 20), GREEN);
    assert!((c.framebuffer().depth_at(20, 20).unwrap() - 0.25).abs() < 1e-6);
}

#[test]
fn none_writes_depth_only() {
    let mut c = double(1);
    pixel_projection(&mut c);
    c.enable(gl::DEPTH_TEST).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
        .unwrap();
    c.draw_buffer(gl::NONE).unwrap();
    quad(&mut c, [0.0, 0.0, 10.0, 10.0], -0.5, [1.0, 0.0, 0.0]);
    assert_eq!(read(&mut c, gl::BACK, 5, 5), BLACK);
    assert!((c.framebuffer().depth_at(5, 5).unwrap() - 0.25).abs() < 1e-6);
    c.draw_buffer(gl::BACK).unwrap();
    quad(&mut c, [0.0, 0.0, 20.0, 10.0], 0.0, [0.0, 1.0, 0.0]);
    assert_eq!(
        read(&mut c, gl::BACK, 5, 5),
        BLACK,
        "behind the depth-only quad"
    );
    assert_eq!(read(&mut c, gl::BACK, 15, 5), GREEN);
}

#[test]
fn single_buffered_has_only_the_front() {
    let mut c = single();
    assert_eq!(
        c.get(gl::DRAW_BUFFER).unwrap().to_ints(),
        vec![gl::FRONT as i32]
    );
    assert_eq!(c.draw_buffer(gl::BACK), Err(GlError::InvalidOperation));
    assert_eq!(c.draw_buffer(gl::BACK_LEFT), Err(GlError::InvalidOperation));
    assert_eq!(c.read_buffer(gl::BACK), Err(GlError::InvalidOperation));
    for mode in [gl::FRONT, gl::FRONT_LEFT, gl::LEFT, gl::FRONT_AND_BACK] {
        c.draw_buffer(mode).unwrap();
        clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
        assert_eq!(read(&mut c, gl::FRONT, 1, 1), RED);
        clear(&mut c, [0.0, 0.0, 0.0, 0.0]);
    }
    c.read_buffer(gl::LEFT).unwrap();
    c.swap_buffers();
    assert!(c.front_frame().is_none());
    assert_eq!(
        c.get(gl::DRAW_BUFFER).unwrap().to_ints(),
        vec![gl::FRONT_AND_BACK as i32]
    );
}

#[test]
fn buffer_errors_follow_the_spec() {
    let mut c = double(1);
    for mode in [
        gl::FRONT_RIGHT,
        gl::BACK_RIGHT,
        gl::RIGHT,
        gl::AUX0,
        gl::AUX3,
    ] {
        assert_eq!(c.draw_buffer(mode), Err(GlError::InvalidOperation));
        assert_eq!(c.read_buffer(mode), Err(GlError::InvalidOperation));
    }
    for mode in [gl::CCW, 0x1234, gl::AUX3 + 1] {
        assert_eq!(c.draw_buffer(mode), Err(GlError::InvalidEnum));
        assert_eq!(c.read_buffer(mode), Err(GlError::InvalidEnum));
    }
    assert_eq!(c.read_buffer(gl::NONE), Err(GlError::InvalidEnum));
    assert_eq!(c.read_buffer(gl::FRONT_AND_BACK), Err(GlError::InvalidEnum));
    // Failing calls change nothing (and make no front plane).
    assert_eq!(
        c.get(gl::DRAW_BUFFER).unwrap().to_ints(),
        vec![gl::BACK as i32]
    );
    assert_eq!(
        c.get(gl::READ_BUFFER).unwrap().to_ints(),
        vec![gl::BACK as i32]
    );
    assert!(c.front_frame().is_none());
    c.begin(gl::POINTS).unwrap();
    assert_eq!(c.draw_buffer(gl::FRONT), Err(GlError::InvalidOperation));
    assert_eq!(c.read_buffer(gl::FRONT), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert!(c.front_frame().is_none());
    // GL_LEFT reads the front left buffer.
    clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, gl::LEFT, 1, 1), BLACK);
    assert_eq!(read(&mut c, gl::BACK_LEFT, 1, 1), RED);
    assert_eq!(read(&mut c, gl::FRONT_LEFT, 1, 1), BLACK);
}

#[test]
fn resize_keeps_the_front_in_use() {
    let mut c = double(1);
    c.draw_buffer(gl::FRONT).unwrap();
    clear(&mut c, [1.0, 0.0, 0.0, 1.0]);
    c.resize(200, 100);
    assert_eq!(read(&mut c, gl::FRONT, 150, 80), BLACK);
    clear(&mut c, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, gl::FRONT, 150, 80), GREEN);
    assert_eq!(read(&mut c, gl::BACK, 150, 80), BLACK);
}

/// The front copied at a swap, with whole-band clears still deferred in some columns,
/// equals the back, settled and as shown.
#[test]
fn front_kept_at_swaps_equals_the_back() {
    let mut c = Context::new(ContextConfig::new(300, 150));
    c.set_threads(1);
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 300.0, 0.0, 150.0, 1.0, -1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c.read_buffer(gl::FRONT).unwrap();
    for (i, rgb) in [[0.2, 0.4, 0.6], [0.9, 0.1, 0.3], [0.0, 0.0, 0.0]]
        .iter()
        .enumerate()
    {
        clear(&mut c, [rgb[0], rgb[1], rgb[2], 1.0]);
        let x = 20.0 + 40.0 * i as f32;
        quad(&mut c, [x, 10.0, x + 50.0, 100.0], 0.0, [1.0, 1.0, 0.0]);
        c.swap_buffers();
        let mut front = Vec::new();
        let mut back = Vec::new();
        c.shown_frame().to_xrgb_top_down(&mut front);
        c.frame().to_xrgb_top_down(&mut back);
        assert!(front == back, "swap {i}: shown");
        let fb = c.framebuffer();
        assert!(
            fb.plane_pixels(Plane::Front) == fb.plane_pixels(Plane::Main),
            "swap {i}"
        );
        assert_eq!(
            read(&mut c, gl::FRONT, x as i32 + 5, 50),
            [255, 255, 0, 255]
        );
    }
}
