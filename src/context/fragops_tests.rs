//! The stencil buffer, the accumulation buffer and occlusion queries through the Rust
//! API: pixels and counts computed by hand, state queries, and the spec's errors.

use super::*;
use crate::gl_enums as gl;

/// A 20 x 10 context with the buffers asked for, pixel-exact 2D (glOrtho(0, w, 0, h)).
fn ctx(stencil: bool, accum: bool) -> Context {
    let mut c = Context::new(ContextConfig {
        stencil,
        accum,
        ..ContextConfig::new(20, 10)
    });
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 20.0, 0.0, 10.0, -1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c
}

fn pixel(c: &mut Context, x: u32, y: u32) -> [u8; 4] {
    c.framebuffer().pixel(x, y)
}

fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    c.get(pname).unwrap().to_ints()
}

#[test]
fn stencil_masks_a_later_draw() {
    let mut c = ctx(true, false);
    assert_eq!(ints(&mut c, gl::STENCIL_BITS), [8]);
    c.clear_stencil(0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
        .unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    // Pass 1: write 1 where x in [0, 10), colors off.
    c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
    c.color_mask(false, false, false, false).unwrap();
    c.rect(0.0, 0.0, 10.0, 10.0).unwrap();
    // Pass 2: a full-window red rect only where the stencil is 1.
    c.color_mask(true, true, true, true).unwrap();
    c.stencil_func(gl::EQUAL, 1, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR).unwrap();
    c.color3f(1.0, 0.0, 0.0);
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(pixel(&mut c, 9, 5), [255, 0, 0, 255]);
    assert_eq!(pixel(&mut c, 10, 5)[..3], [0, 0, 0]);
    let s = c.read_stencil(8, 0, 4, 1).unwrap();
    assert_eq!(s, [2, 2, 0, 0]);
    // Points and lines take the same test (general path).
    c.stencil_func(gl::EQUAL, 2, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::ZERO).unwrap();
    c.color3f(0.0, 1.0, 0.0);
    c.begin(gl::POINTS).unwrap();
    c.vertex2f(3.5, 3.5); // stencil 2: drawn, becomes 0
    c.vertex2f(13.5, 3.5); // stencil 0: not drawn
    c.end().unwrap();
    c.begin(gl::LINES).unwrap();
    c.vertex2f(0.0, 7.5);
    c.vertex2f(20.0, 7.5);
    c.end().unwrap();
    assert_eq!(pixel(&mut c, 3, 3), [0, 255, 0, 255]);
    assert_eq!(pixel(&mut c, 13, 3)[..3], [0, 0, 0]);
    assert_eq!(pixel(&mut c, 5, 7), [0, 255, 0, 255]);
    assert_eq!(pixel(&mut c, 15, 7)[..3], [0, 0, 0]);
    assert_eq!(c.read_stencil(2, 3, 3, 1).unwrap(), [2, 0, 2]);
    assert_eq!(c.read_stencil(9, 7, 2, 1).unwrap(), [0, 0]);
}

#[test]
fn stencil_op_on_depth_fail_and_pass() {
    let mut c = ctx(true, false);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
        .unwrap();
    c.enable(gl::DEPTH_TEST).unwrap();
    // A near rect over the left half (z = 0.5 in window depth 0.25).
    c.begin(gl::QUADS).unwrap();
    for (x, y) in [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)] {
        c.vertex3f(x, y, 0.5); // eye z 0.5: window depth 0.25
    }
    c.end().unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    c.stencil_func(gl::ALWAYS, 0, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::INVERT, gl::INCR_WRAP).unwrap();
    c.stencil_mask(0x0F).unwrap();
    // A farther full rect: depth fails on the left (INVERT, low bits only), passes on
    // the right (INCR_WRAP).
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0F, 1]);
    // DECR_WRAP from 0 through the mask 0x0F: 0xFF & 0x0F.
    c.stencil_op(gl::DECR_WRAP, gl::DECR_WRAP, gl::DECR_WRAP)
        .unwrap();
    c.stencil_mask(0xFF).unwrap();
    c.disable(gl::DEPTH_TEST).unwrap();
    c.stencil_func(gl::NOTEQUAL, 0, 0xFF).unwrap();
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    // 0x0F -> 0x0E (passes), 1 -> 0.
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0E, 0]);
    // Stencil fails now on the right (0 == 0): DECR_WRAP: 0xFF.
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0D, 0xFF]);
}

#[test]
fn stencil_clear_is_scissored_and_masked() {
    let mut c = ctx(true, false);
    c.clear_stencil(0x1F0).unwrap(); // low 8 bits: 0xF0
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(5, 2, 3, 4).unwrap();
    c.stencil_mask(0x3C).unwrap();
    c.clear_stencil(0x0F).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    // Inside: (0xF0 & !0x3C) | (0x0F & 0x3C) = 0xC0 | 0x0C = 0xCC.
    assert_eq!(
        c.read_stencil(4, 2, 5, 1).unwrap(),
        [0xF0, 0xCC, 0xCC, 0xCC, 0xF0]
    );
    assert_eq!(c.read_stencil(5, 6, 1, 1).unwrap(), [0xF0]);
    assert_eq!(c.read_stencil(5, 5, 1, 1).unwrap(), [0xCC]);
    // A read partly outside the window reads 0 there.
    assert_eq!(c.read_stencil(-1, 9, 2, 2).unwrap(), [0, 0xF0, 0, 0]);
}

#[test]
fn without_a_stencil_buffer_the_test_passes() {
    let mut c = ctx(false, false);
    assert_eq!(ints(&mut c, gl::STENCIL_BITS), [0]);
    c.enable(gl::STENCIL_TEST).unwrap();
    assert!(c.is_enabled(gl::STENCIL_TEST).unwrap());
    c.stencil_func(gl::NEVER, 0, 0xFF).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.color3f(0.0, 0.0, 1.0);
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(pixel(&mut c, 4, 4), [0, 0, 255, 255]);
    assert_eq!(c.read_stencil(0, 0, 1, 1), Err(GlError::InvalidOperation));
}

#[test]
fn stencil_state_queries_and_errors() {
    let mut c = ctx(true, false);
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::ALWAYS as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [-1]);
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [-1]);
    assert_eq!(ints(&mut c, gl::STENCIL_REF), [0]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::KEEP as i32]);
    assert!(!c.get(gl::STENCIL_TEST).unwrap().to_bools()[0]);
    c.stencil_func(gl::GEQUAL, 300, 0x7F).unwrap();
    c.stencil_op(gl::INCR_WRAP, gl::DECR, gl::INVERT).unwrap();
    c.stencil_mask(0x35).unwrap();
    c.clear_stencil(77).unwrap();
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::GEQUAL as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_REF), [255]); // clamped to 2^8 - 1
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [0x7F]);
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [0x35]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::INCR_WRAP as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_PASS_DEPTH_FAIL), [gl::DECR as i32]);
    assert_eq!(
        ints(&mut c, gl::STENCIL_PASS_DEPTH_PASS),
        [gl::INVERT as i32]
    );
    assert_eq!(ints(&mut c, gl::STENCIL_CLEAR_VALUE), [77]);
    // Bad enums change nothing.
    assert_eq!(c.stencil_func(0x1234, 1, 1), Err(GlError::InvalidEnum));
    assert_eq!(
        c.stencil_op(gl::KEEP, gl::KEEP, gl::ADD),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.stencil_op(gl::NEVER, gl::KEEP, gl::KEEP),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::GEQUAL as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [0x7F]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::INCR_WRAP as i32]);
    assert_eq!(
        ints(&mut c, gl::STENCIL_PASS_DEPTH_PASS),
        [gl::INVERT as i32]
    );
    // glIndexMask: accepted, no effect; GL_DITHER accepted.
    c.index_mask(0).unwrap();
    c.enable(gl::DITHER).unwrap();
    c.disable(gl::DITHER).unwrap();
    // Between glBegin and glEnd.
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.stencil_func(gl::LESS, 0, 0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.stencil_mask(0), Err(GlError::InvalidOperation));
    assert_eq!(c.clear_stencil(0), Err(GlError::InvalidOperation));
    assert_eq!(c.index_mask(0), Err(GlError::InvalidOperation));
    assert_eq!(c.accum(gl::LOAD, 1.0), Err(GlError::InvalidOperation));
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, 1),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [0x35]);
}

#[test]
fn accum_load_accum_return_with_known_colors() {
    let mut c = ctx(false, true);
    assert_eq!(ints(&mut c, gl::ACCUM_RED_BITS), [16]);
    assert_eq!(ints(&mut c, gl::ACCUM_ALPHA_BITS), [16]);
    // Color (0.4, 0.8, 0.2) loaded at 0.5, then (0.2, 0.2, 1) accumulated at 0.5:
    // 0.3, 0.5, 0.6 (up to 16-bit truncation), returned at 1.
    c.clear_color(0.4, 0.8, 0.2, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.accum(gl::LOAD, 0.5).unwrap();
    c.clear_color(0.2, 0.2, 1.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.accum(gl::ACCUM, 0.5).unwrap();
    c.accum(gl::RETURN, 1.0).unwrap();
    let p = pixel(&mut c, 3, 3);
    // 102/255 * 0.5 + 51/255 * 0.5 = 0.3 -> 76.5: the truncated sums give 76 (76.49...).
    assert_eq!(p[..3], [76, 127, 153]);
    // MULT 0.5 then ADD 0.25, RETURN at 0.5 in the scissor box only, red masked off.
    // Stored g: 13106 + 3276 = 16382, halved 8191, + 8191 (0.25 * 32767 truncated) =
    // 16382; returned: 16382 / 32767 * 0.5 * 255 = 63.7 -> 64. b: 3276 + 16383 = 19659,
    // halved 9829, + 8191 = 18020: 70.1 -> 70.
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(0, 0, 10, 10).unwrap();
    c.accum(gl::MULT, 0.5).unwrap();
    c.accum(gl::ADD, 0.25).unwrap();
    c.color_mask(false, true, true, true).unwrap();
    c.accum(gl::RETURN, 0.5).unwrap();
    let inside = pixel(&mut c, 2, 2);
    let outside = pixel(&mut c, 15, 2);
    assert_eq!(inside[..3], [76, 64, 70]); // red masked
    assert_eq!(outside[..3], [76, 127, 153]);
    // glClear(GL_ACCUM_BUFFER_BIT) within the scissor box.
    c.clear_accum(-2.0, 0.5, 1.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::ACCUM_CLEAR_VALUE).unwrap().to_doubles(),
        [-1.0, 0.5, 1.0, 1.0]
    );
    c.color_mask(true, true, true, true).unwrap();
    c.clear(gl::ACCUM_BUFFER_BIT).unwrap();
    c.accum(gl::RETURN, 1.0).unwrap();
    assert_eq!(pixel(&mut c, 2, 2)[..3], [0, 127, 255]);
    // Bad op: INVALID_ENUM, nothing changes.
    assert_eq!(c.accum(gl::ZERO, 1.0), Err(GlError::InvalidEnum));
}

#[test]
fn accum_without_a_buffer_is_an_error() {
    let mut c = ctx(false, false);
    assert_eq!(ints(&mut c, gl::ACCUM_GREEN_BITS), [0]);
    assert_eq!(c.accum(gl::ACCUM, 1.0), Err(GlError::InvalidOperation));
    assert_eq!(c.accum(0x9999, 1.0), Err(GlError::InvalidEnum));
    // glClear of a missing accumulation buffer is no error.
    c.clear(gl::ACCUM_BUFFER_BIT).unwrap();
}

#[test]
fn occlusion_query_counts_a_known_rectangle() {
    for threads in [1, 3] {
        let mut c = ctx(true, false);
        c.set_threads(threads);
        let ids = c.gen_queries(2).unwrap();
        assert_eq!(ids.len(), 2);
        assert!(
            !c.is_query(ids[0]).unwrap(),
            "no object before glBeginQuery"
        );
        c.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
            .unwrap();
        c.begin_query(gl::SAMPLES_PASSED, ids[0]).unwrap();
        assert!(c.is_query(ids[0]).unwrap());
        assert_eq!(
            c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY),
            Ok(ids[0] as i32)
        );
        // 7 x 6 pixels, with the color mask off (still counted).
        c.color_mask(false, false, false, false).unwrap();
        c.rect(2.0, 1.0, 9.0, 7.0).unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Ok(0));
        // The second query: a 20 x 10 rect behind the first where depth is tested, and
        // only where the stencil (set to 1 by a 5 x 10 rect) is 0.
        c.enable(gl::DEPTH_TEST).unwrap();
        c.rect(2.0, 1.0, 9.0, 7.0).unwrap(); // depth 0.5 written
        c.enable(gl::STENCIL_TEST).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
        c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
        c.rect(15.0, 0.0, 20.0, 10.0).unwrap(); // depth 0.5 too
        c.stencil_func(gl::EQUAL, 0, 0xFF).unwrap();
        c.depth_func(gl::LESS).unwrap();
        c.begin_query(gl::SAMPLES_PASSED, ids[1]).unwrap();
        c.rect(0.0, 0.0, 20.0, 10.0).unwrap(); // same depth: LESS fails on the 42 pixels
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        // 200 - 50 (stencil) - 42 (depth) = 108.
        assert_eq!(c.get_query_object(ids[1], gl::QUERY_RESULT), Ok(108));
        assert_eq!(
            c.get_query_object(ids[0], gl::QUERY_RESULT_AVAILABLE),
            Ok(1)
        );
        assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), Ok(42));
        // A query begun again starts from 0.
        c.begin_query(gl::SAMPLES_PASSED, ids[0]).unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), Ok(0));
        c.delete_queries(&ids).unwrap();
        assert!(!c.is_query(ids[1]).unwrap());
    }
}

#[test]
fn query_errors() {
    let mut c = ctx(false, false);
    assert_eq!(c.gen_queries(-1), Err(GlError::InvalidValue));
    let ids = c.gen_queries(1).unwrap();
    let id = ids[0];
    assert_eq!(c.begin_query(gl::TEXTURE_2D, id), Err(GlError::InvalidEnum));
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, 0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.end_query(gl::SAMPLES_PASSED),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.end_query(gl::ALWAYS), Err(GlError::InvalidEnum));
    // Not yet an object.
    assert_eq!(
        c.get_query_object(id, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    c.begin_query(gl::SAMPLES_PASSED, id).unwrap();
    // One active query at a time; the active one's result cannot be read.
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, id + 1),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.get_query_object(id, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.get_query(gl::SAMPLES_PASSED, gl::QUERY_RESULT),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.get_query(gl::DEPTH_TEST, gl::CURRENT_QUERY),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.get_query(gl::SAMPLES_PASSED, gl::QUERY_COUNTER_BITS),
        Ok(64)
    );
    c.rect(0.0, 0.0, 4.0, 4.0).unwrap();
    c.end_query(gl::SAMPLES_PASSED).unwrap();
    assert_eq!(
        c.get_query_object(id, gl::CURRENT_QUERY),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.get_query_object(id, gl::QUERY_RESULT), Ok(16));
    assert_eq!(
        c.get_query_object(id + 7, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    // Deleting the active query ends it.
    c.begin_query(gl::SAMPLES_PASSED, id).unwrap();
    c.delete_queries(&[id, 0, 12345]).unwrap();
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Ok(0));
    assert_eq!(
        c.end_query(gl::SAMPLES_PASSED),
        Err(GlError::InvalidOperation)
    );
    // Without a query, untextured rendering keeps the fast spans.
    c.validate();
    assert!(!c.derived.ops.needs_general_fragments());
}

#[test]
fn read_pixels_of_stencil_indices() {
    let mut c = ctx(true, false);
    c.clear_stencil(0xC8).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    c.stencil_func(gl::ALWAYS, 7, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
    c.rect(1.0, 0.0, 2.0, 1.0).unwrap(); // pixel (1, 0): 7
    let mut ub = [0u8; 3];
    c.read_pixels(0, 0, 3, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut ub)
        .unwrap();
    assert_eq!(ub, [0xC8, 7, 0xC8]);
    let mut f = [0u8; 8];
    c.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::FLOAT, &mut f)
        .unwrap();
    assert_eq!(f32::from_ne_bytes(f[..4].try_into().unwrap()), 200.0);
    assert_eq!(f32::from_ne_bytes(f[4..].try_into().unwrap()), 7.0);
    let mut us = [0u8; 4];
    c.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_SHORT, &mut us)
        .unwrap();
    assert_eq!(us, [200u16.to_ne_bytes(), 7u16.to_ne_bytes()].concat()[..]);
    let mut b = [0u8; 1];
    c.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::BYTE, &mut b)
        .unwrap();
    assert_eq!(b, [0x48]); // 0xC8's low 7 bits
    // Without a stencil buffer: GL_INVALID_OPERATION.
    let mut none = ctx(false, false);
    assert_eq!(
        none.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut b),
        Err(GlError::InvalidOperation)
    );
}

/// Textured triangles (the fast textured span with GL_MODULATE, the general one with
/// GL_DECAL) take the stencil test and count for a query like untextured ones.
#[test]
fn textured_spans_take_the_stencil_test_and_count() {
    for env in [gl::MODULATE, gl::DECAL] {
        let mut c = ctx(true, false);
        let tex = c.gen_textures(1).unwrap()[0];
        c.bind_texture(gl::TEXTURE_2D, tex).unwrap();
        let texels = [0u8, 255, 0, 255].repeat(4); // 2 x 2 green
        c.tex_image(
            2,
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            [2, 2, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        )
        .unwrap();
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_MIN_FILTER,
            &[gl::NEAREST as f32],
        )
        .unwrap();
        c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[env as f32])
            .unwrap();
        c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
            .unwrap();
        c.enable(gl::STENCIL_TEST).unwrap();
        // Stencil 1 on the left 5 columns.
        c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
        c.color_mask(false, false, false, false).unwrap();
        c.rect(0.0, 0.0, 5.0, 10.0).unwrap();
        c.color_mask(true, true, true, true).unwrap();
        // A textured full-window quad where the stencil is 1, counted.
        c.enable(gl::TEXTURE_2D).unwrap();
        c.stencil_func(gl::EQUAL, 1, 0xFF).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR).unwrap();
        let q = c.gen_queries(1).unwrap()[0];
        c.begin_query(gl::SAMPLES_PASSED, q).unwrap();
        c.color3f(1.0, 1.0, 1.0);
        c.begin(gl::QUADS).unwrap();
        for (s, t, x, y) in [
            (0.0, 0.0, 0.0, 0.0),
            (1.0, 0.0, 20.0, 0.0),
            (1.0, 1.0, 20.0, 10.0),
            (0.0, 1.0, 0.0, 10.0),
        ] {
            c.tex_coord4f(s, t, 0.0, 1.0);
            c.vertex2f(x, y);
        }
        c.end().unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(
            c.get_query_object(q, gl::QUERY_RESULT),
            Ok(50),
            "env {env:#x}"
        );
        assert_eq!(pixel(&mut c, 4, 4)[..3], [0, 255, 0], "env {env:#x}");
        assert_eq!(pixel(&mut c, 5, 4)[..3], [0, 0, 0], "env {env:#x}");
        assert_eq!(c.read_stencil(3, 0, 4, 1).unwrap(), [2, 2, 0, 0]);
    }
}

/// glDrawPixels(GL_STENCIL_INDEX) at window (2, 1): the values land where the rectangle
/// is, read back as glReadPixels(GL_STENCIL_INDEX) does; nothing else changes.
#[test]
fn draw_pixels_of_stencil_indices() {
    let mut c = ctx(true, false);
    c.clear_stencil(9).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT | gl::COLOR_BUFFER_BIT)
        .unwrap();
    c.window_pos(2.0, 1.0, 0.0).unwrap();
    // Rows of 3 bytes, padded to the unpack alignment of 4.
    let v = [1u8, 2, 3, 0, 4, 5, 6];
    c.draw_pixels(3, 2, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &v)
        .unwrap();
    assert_eq!(
        c.read_stencil(1, 1, 5, 2).unwrap(),
        [9, 1, 2, 3, 9, 9, 4, 5, 6, 9]
    );
    assert_eq!(c.read_stencil(2, 0, 3, 1).unwrap(), [9; 3]);
    assert_eq!(c.read_stencil(2, 3, 3, 1).unwrap(), [9; 3]);
    // Read back through the pixel path too.
    let mut out = [0u8; 7];
    c.read_pixels(2, 1, 3, 2, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut out)
        .unwrap();
    assert_eq!([&out[..3], &out[4..]], [&v[..3], &v[4..]]);
    // The color buffer is not touched.
    assert_eq!(pixel(&mut c, 2, 1), [0, 0, 0, 0]);
    // Other types: GL_UNSIGNED_SHORT 0x1234 keeps its low 8 bits (section 3.6.4, the
    // final conversion masks the index by 2^8 - 1); GL_FLOAT 7.0 is index 7.
    c.window_pos(10.0, 5.0, 0.0).unwrap();
    c.draw_pixels(
        1,
        1,
        gl::STENCIL_INDEX,
        gl::UNSIGNED_SHORT,
        &0x1234u16.to_ne_bytes(),
    )
    .unwrap();
    c.window_pos(11.0, 5.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::FLOAT, &7.0f32.to_ne_bytes())
        .unwrap();
    // GL_BITMAP: bits as indices 0 and 1 (MSB first).
    c.window_pos(12.0, 5.0, 0.0).unwrap();
    c.draw_pixels(4, 1, gl::STENCIL_INDEX, gl::BITMAP, &[0b1010_0000])
        .unwrap();
    assert_eq!(c.read_stencil(10, 5, 6, 1).unwrap(), [0x34, 7, 1, 0, 1, 0]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// The stencil write mask, the scissor box and zoom apply; the stencil and depth tests,
/// the color mask and an occlusion query do not (GL 1.5 section 4.3.1: the stencil
/// indices bypass every per-fragment operation but the scissor and ownership tests).
#[test]
fn stencil_pixels_take_the_write_mask_scissor_and_zoom_but_no_tests() {
    let mut c = ctx(true, false);
    c.clear_stencil(0xF0).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
        .unwrap();
    // Tests that would reject (or change) every fragment.
    c.enable(gl::STENCIL_TEST).unwrap();
    c.stencil_func(gl::NEVER, 0, 0xFF).unwrap();
    c.stencil_op(gl::ZERO, gl::ZERO, gl::ZERO).unwrap();
    c.enable(gl::DEPTH_TEST).unwrap();
    c.depth_func(gl::NEVER).unwrap();
    c.color_mask(false, false, false, false).unwrap();
    // Write mask 0x0F: (0xF0 & !0x0F) | (0xAB & 0x0F) = 0xFB.
    c.stencil_mask(0x0F).unwrap();
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[0xAB])
        .unwrap();
    assert_eq!(c.read_stencil(0, 0, 2, 1).unwrap(), [0xFB, 0xF0]);
    // Mask 0: nothing written.
    c.stencil_mask(0).unwrap();
    c.window_pos(1.0, 0.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[0x00])
        .unwrap();
    assert_eq!(c.read_stencil(1, 0, 1, 1).unwrap(), [0xF0]);
    // Zoom 2 x 3 of a 2 x 1 image at (4, 2), scissored to x < 6 and y < 4.
    c.stencil_mask(0xFF).unwrap();
    c.pixel_zoom(2.0, 3.0).unwrap();
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(0, 0, 7, 4).unwrap();
    c.window_pos(4.0, 2.0, 0.0).unwrap();
    c.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1, 2])
        .unwrap();
    c.disable(gl::SCISSOR_TEST).unwrap();
    c.disable(gl::STENCIL_TEST).unwrap();
    for y in 1..6 {
        let want: &[u8] = match y {
            2 | 3 => &[0xF0, 1, 1, 2, 0xF0, 0xF0],
            _ => &[0xF0; 6],
        };
        assert_eq!(c.read_stencil(3, y, 6, 1).unwrap(), want, "row {y}");
    }
    // Negative zoom flips: at (10, 1) with zoom (-1, 1) the image goes left of x = 10.
    c.pixel_zoom(-1.0, 1.0).unwrap();
    c.window_pos(10.0, 1.0, 0.0).unwrap();
    c.draw_pixels(3, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[7, 8, 9])
        .unwrap();
    assert_eq!(c.read_stencil(6, 1, 5, 1).unwrap(), [0xF0, 9, 8, 7, 0xF0]);
    // The depth buffer was not written (the depth test did not run on them).
    c.pixel_zoom(1.0, 1.0).unwrap();
    c.depth_func(gl::LESS).unwrap();
    c.color_mask(true, true, true, true).unwrap();
    c.color3f(1.0, 0.0, 0.0);
    c.window_pos(4.0, 2.0, 0.5).unwrap();
    c.draw_pixels(1, 1, gl::RED, gl::UNSIGNED_BYTE, &[255])
        .unwrap();
    assert_eq!(pixel(&mut c, 4, 2)[0], 255);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// The index shift and offset, then GL_MAP_STENCIL (section 3.6.4), on drawn and copied
/// indices.
#[test]
fn stencil_pixels_go_through_shift_offset_and_map() {
    let mut c = ctx(true, false);
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    // 5 << 1 + 3 = 13; 200 << 1 + 3 = 403, masked to 8 bits: 147.
    c.pixel_transfer(gl::INDEX_SHIFT, 1.0).unwrap();
    c.pixel_transfer(gl::INDEX_OFFSET, 3.0).unwrap();
    c.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[5, 200])
        .unwrap();
    assert_eq!(c.read_stencil(0, 0, 2, 1).unwrap(), [13, 147]);
    // Shift -2, offset -1: 13 >> 2 - 1 = 2.
    c.pixel_transfer(gl::INDEX_SHIFT, -2.0).unwrap();
    c.pixel_transfer(gl::INDEX_OFFSET, -1.0).unwrap();
    c.window_pos(2.0, 0.0, 0.0).unwrap();
    c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[13])
        .unwrap();
    assert_eq!(c.read_stencil(2, 0, 1, 1).unwrap(), [2]);
    // The map S_TO_S of 4 entries, looked up by index & 3 after shift and offset.
    c.pixel_transfer(gl::INDEX_SHIFT, 0.0).unwrap();
    c.pixel_transfer(gl::INDEX_OFFSET, 1.0).unwrap();
    c.pixel_map(
        gl::PIXEL_MAP_S_TO_S,
        MapType::Float,
        &[10.0, 20.0, 30.0, 40.0],
    )
    .unwrap();
    c.pixel_transfer(gl::MAP_STENCIL, 1.0).unwrap();
    c.window_pos(3.0, 0.0, 0.0).unwrap();
    // 0 + 1 = 1: 20; 6 + 1 = 7, 7 & 3 = 3: 40.
    c.draw_pixels(2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[0, 6])
        .unwrap();
    assert_eq!(c.read_stencil(3, 0, 2, 1).unwrap(), [20, 40]);
    // glCopyPixels(GL_STENCIL) of (0..5, 0) to (10, 2) through the same transfer: the
    // values read (13, 147, 2, 20, 40) plus 1, mapped: 147+1 = 148 & 3 = 0 -> 10 ...
    c.window_pos(10.0, 2.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 5, 1, gl::STENCIL).unwrap();
    assert_eq!(c.read_stencil(10, 2, 5, 1).unwrap(), [30, 10, 40, 20, 20]);
    // Without the transfer: a plain copy.
    c.pixel_transfer(gl::MAP_STENCIL, 0.0).unwrap();
    c.pixel_transfer(gl::INDEX_OFFSET, 0.0).unwrap();
    c.window_pos(10.0, 3.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 5, 1, gl::STENCIL).unwrap();
    assert_eq!(c.read_stencil(10, 3, 5, 1).unwrap(), [13, 147, 2, 20, 40]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// glCopyPixels(GL_STENCIL): the source is read whole first (overlapping rectangles),
/// zoomed, through the write mask; parts outside the window are not copied.
#[test]
fn copy_pixels_of_stencil_overlap_zoom_and_mask() {
    let mut c = ctx(true, false);
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.window_pos(0.0, 0.0, 0.0).unwrap();
    c.draw_pixels(4, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1, 2, 3, 4])
        .unwrap();
    // Overlapping copy one to the right.
    c.window_pos(1.0, 0.0, 0.0).unwrap();
    c.copy_pixels(0, 0, 4, 1, gl::STENCIL).unwrap();
    assert_eq!(c.read_stencil(0, 0, 6, 1).unwrap(), [1, 1, 2, 3, 4, 0]);
    // Zoom 2 x 2 with write mask 0x02: 1 -> 0, 2 -> 2.
    c.stencil_mask(0x02).unwrap();
    c.pixel_zoom(2.0, 2.0).unwrap();
    c.window_pos(8.0, 4.0, 0.0).unwrap();
    c.copy_pixels(1, 0, 2, 1, gl::STENCIL).unwrap();
    for y in [4, 5] {
        assert_eq!(c.read_stencil(7, y, 6, 1).unwrap(), [0, 0, 0, 2, 2, 0]);
    }
    assert_eq!(c.read_stencil(8, 6, 4, 1).unwrap(), [0; 4]);
    // A source partly left of the window: only the part inside is copied, where it goes.
    c.stencil_mask(0xFF).unwrap();
    c.pixel_zoom(1.0, 1.0).unwrap();
    c.window_pos(14.0, 8.0, 0.0).unwrap();
    c.copy_pixels(-2, 0, 4, 1, gl::STENCIL).unwrap();
    assert_eq!(c.read_stencil(14, 8, 4, 1).unwrap(), [0, 0, 1, 1]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

/// Without a stencil buffer, drawing or copying stencil indices is GL_INVALID_OPERATION
/// and changes nothing; so is either between glBegin and glEnd. An invalid raster
/// position draws nothing.
#[test]
fn stencil_pixels_errors() {
    let mut none = ctx(false, false);
    none.window_pos(0.0, 0.0, 0.0).unwrap();
    assert_eq!(
        none.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        none.copy_pixels(0, 0, 1, 1, gl::STENCIL),
        Err(GlError::InvalidOperation)
    );
    let mut c = ctx(true, false);
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    // Bad sizes and types, as for the other formats.
    assert_eq!(
        c.draw_pixels(-1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.draw_pixels(2, 2, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_SHORT_5_6_5, &[1, 2]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.copy_pixels(0, 0, -1, 1, gl::STENCIL),
        Err(GlError::InvalidValue)
    );
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.copy_pixels(0, 0, 1, 1, gl::STENCIL),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    // An invalid raster position (outside the view volume): nothing drawn.
    c.raster_pos(0.0, 0.0, 5.0, 1.0).unwrap();
    c.draw_pixels(1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &[1])
        .unwrap();
    c.copy_pixels(0, 0, 1, 1, gl::STENCIL).unwrap();
    assert_eq!(c.read_stencil(0, 0, 1, 1).unwrap(), [0]);
    assert_eq!(
        none.read_stencil(0, 0, 1, 1),
        Err(GlError::InvalidOperation)
    );
}
