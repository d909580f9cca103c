//! Display lists through the Rust API: what is compiled, what runs when, nesting, names
//! and errors, each checked against the spec (GL 1.5 section 5.4).

use super::*;
use crate::gl_enums as gl;
use crate::state::transform::MatrixMode;

fn ctx() -> Context {
    Context::new(ContextConfig::new(8, 8))
}

fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    c.get(pname).unwrap().to_ints()
}

/// The x translation of the modelview matrix.
fn tx(c: &Context) -> f32 {
    c.matrix(MatrixMode::Modelview).w_axis.x
}

fn translate_x(c: &mut Context, x: f32) {
    c.command(move |c| c.translate(x, 0.0, 0.0)).unwrap();
}

#[test]
fn compile_records_without_executing_and_call_replays() {
    let mut c = ctx();
    c.new_list(5, gl::COMPILE).unwrap();
    assert_eq!(ints(&mut c, gl::LIST_INDEX), [5]);
    assert_eq!(ints(&mut c, gl::LIST_MODE), [gl::COMPILE as i32]);
    c.command(|c| {
        c.color4f(0.5, 0.25, 1.0, 1.0);
        Ok(())
    })
    .unwrap();
    translate_x(&mut c, 2.0);
    // Nothing ran yet.
    assert_eq!(c.current().color, glam::Vec4::ONE);
    assert_eq!(tx(&c), 0.0);
    // Not a list until glEndList.
    assert!(!c.is_list(5).unwrap());
    c.end_list().unwrap();
    assert!(c.is_list(5).unwrap());
    assert_eq!(ints(&mut c, gl::LIST_INDEX), [0]);
    assert_eq!(ints(&mut c, gl::LIST_MODE), [0]);
    c.call_list(5);
    assert_eq!(c.current().color, glam::Vec4::new(0.5, 0.25, 1.0, 1.0));
    assert_eq!(tx(&c), 2.0);
    // Every call replays against the state of the moment.
    c.call_list(5);
    assert_eq!(tx(&c), 4.0);
}

#[test]
fn compile_and_execute_runs_as_it_records() {
    let mut c = ctx();
    c.new_list(1, gl::COMPILE_AND_EXECUTE).unwrap();
    assert_eq!(
        ints(&mut c, gl::LIST_MODE),
        [gl::COMPILE_AND_EXECUTE as i32]
    );
    translate_x(&mut c, 3.0);
    assert_eq!(tx(&c), 3.0);
    c.end_list().unwrap();
    c.call_list(1);
    assert_eq!(tx(&c), 6.0);
}

#[test]
fn errors_of_compiled_commands_come_when_they_run() {
    let mut c = ctx();
    c.new_list(1, gl::COMPILE).unwrap();
    let r = c.command(|c| c.enable(0x1234));
    assert_eq!(r, Ok(()));
    c.end_list().unwrap();
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.call_list(1);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // In COMPILE_AND_EXECUTE mode the execution reports it.
    c.new_list(2, gl::COMPILE_AND_EXECUTE).unwrap();
    assert_eq!(c.command(|c| c.enable(0x1234)), Err(GlError::InvalidEnum));
    c.end_list().unwrap();
}

#[test]
fn new_list_and_end_list_errors() {
    let mut c = ctx();
    assert_eq!(c.new_list(0, gl::COMPILE), Err(GlError::InvalidValue));
    assert_eq!(c.new_list(1, gl::FLOAT), Err(GlError::InvalidEnum));
    assert_eq!(c.end_list(), Err(GlError::InvalidOperation));
    c.new_list(1, gl::COMPILE).unwrap();
    assert_eq!(c.new_list(2, gl::COMPILE), Err(GlError::InvalidOperation));
    // The open list is still list 1.
    assert_eq!(ints(&mut c, gl::LIST_INDEX), [1]);
    c.end_list().unwrap();
    // Between glBegin and glEnd.
    c.begin(gl::POINTS).unwrap();
    assert_eq!(c.new_list(3, gl::COMPILE), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert!(!c.is_list(3).unwrap());
}

#[test]
fn end_list_replaces_an_older_list_of_the_same_name() {
    let mut c = ctx();
    c.new_list(1, gl::COMPILE).unwrap();
    translate_x(&mut c, 1.0);
    c.end_list().unwrap();
    c.new_list(1, gl::COMPILE).unwrap();
    translate_x(&mut c, 10.0);
    // While the new one is compiled, calling the name runs the old one.
    c.command(|c| {
        c.call_list(1);
        Ok(())
    })
    .unwrap();
    c.end_list().unwrap();
    c.call_list(1);
    // 10 from the new list, plus 1 from the old one it called... which is now itself:
    // the call is by name, so it finds the new list, nesting until the limit.
    assert_eq!(tx(&c), 10.0 * MAX_LIST_NESTING as f32);
}

#[test]
fn calls_are_by_name_when_they_run() {
    let mut c = ctx();
    c.new_list(1, gl::COMPILE).unwrap();
    c.command(|c| {
        c.call_list(2);
        Ok(())
    })
    .unwrap();
    c.end_list().unwrap();
    // List 2 does not exist yet: nothing happens.
    c.call_list(1);
    assert_eq!(tx(&c), 0.0);
    c.new_list(2, gl::COMPILE).unwrap();
    translate_x(&mut c, 7.0);
    c.end_list().unwrap();
    c.call_list(1);
    assert_eq!(tx(&c), 7.0);
}

#[test]
fn nesting_stops_at_the_limit() {
    let mut c = ctx();
    assert_eq!(ints(&mut c, gl::MAX_LIST_NESTING), [64]);
    // A chain of 100 lists, each moving 1 and calling the next.
    for n in 1..=100u32 {
        c.new_list(n, gl::COMPILE).unwrap();
        translate_x(&mut c, 1.0);
        c.command(move |c| {
            c.call_list(n + 1);
            Ok(())
        })
        .unwrap();
        c.end_list().unwrap();
    }
    c.call_list(1);
    // Lists 1..=64 ran; the 65th call, 65 deep, is ignored.
    assert_eq!(tx(&c), 64.0);
    // The depth is back to 0 afterwards.
    c.call_list(1);
    assert_eq!(tx(&c), 128.0);
}

#[test]
fn gen_lists_reserves_consecutive_names() {
    let mut c = ctx();
    assert_eq!(c.gen_lists(0), Ok(0));
    assert_eq!(c.gen_lists(-1), Err(GlError::InvalidValue));
    let a = c.gen_lists(3).unwrap();
    assert!(a > 0);
    for n in a..a + 3 {
        assert!(c.is_list(n).unwrap(), "{n}");
    }
    let b = c.gen_lists(2).unwrap();
    assert!(b >= a + 3, "{a} {b}");
    // An empty reserved list calls as nothing.
    c.call_list(a);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // Deleting frees the names; unused names in the range are ignored.
    c.delete_lists(a, 100).unwrap();
    for n in a..a + 5 {
        assert!(!c.is_list(n).unwrap(), "{n}");
    }
    assert_eq!(c.delete_lists(1, -1), Err(GlError::InvalidValue));
    assert!(!c.is_list(0).unwrap());
    // Names near the top: a run that would overflow takes the first gap instead.
    c.new_list(u32::MAX, gl::COMPILE).unwrap();
    c.end_list().unwrap();
    let g = c.gen_lists(4).unwrap();
    assert_eq!(g, 1);
}

#[test]
fn call_lists_adds_the_base_of_the_moment() {
    let mut c = ctx();
    for (n, x) in [(10u32, 1.0f32), (11, 2.0), (20, 100.0), (21, 200.0)] {
        c.new_list(n, gl::COMPILE).unwrap();
        translate_x(&mut c, x);
        c.end_list().unwrap();
    }
    // A list that calls offsets 0 and 1: the base is read when it runs.
    c.new_list(1, gl::COMPILE).unwrap();
    c.command(|c| {
        c.call_lists(&[0, 1]);
        Ok(())
    })
    .unwrap();
    c.end_list().unwrap();
    c.list_base(10).unwrap();
    assert_eq!(ints(&mut c, gl::LIST_BASE), [10]);
    c.call_list(1);
    assert_eq!(tx(&c), 3.0);
    c.list_base(20).unwrap();
    c.call_list(1);
    assert_eq!(tx(&c), 303.0);
}

#[test]
fn call_lists_reads_every_type() {
    use crate::context::call_lists_offsets as o;
    assert_eq!(o(gl::UNSIGNED_BYTE, &[1, 255]), Ok(vec![1, 255]));
    assert_eq!(o(gl::BYTE, &[1, 0xff]), Ok(vec![1, u32::MAX]));
    let s: Vec<u8> = [-2i16, 300].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(o(gl::SHORT, &s), Ok(vec![(-2i32) as u32, 300]));
    let us: Vec<u8> = [65535u16, 3].iter().flat_map(|v| v.to_ne_bytes()).collect();
    assert_eq!(o(gl::UNSIGNED_SHORT, &us), Ok(vec![65535, 3]));
    let i: Vec<u8> = [-5i32, 70000]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert_eq!(o(gl::INT, &i), Ok(vec![(-5i32) as u32, 70000]));
    assert_eq!(o(gl::UNSIGNED_INT, &i), Ok(vec![(-5i32) as u32, 70000]));
    let f: Vec<u8> = [3.0f32, 41.9]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert_eq!(o(gl::FLOAT, &f), Ok(vec![3, 41]));
    // 2, 3 and 4 bytes: big-endian whatever the machine.
    assert_eq!(o(gl::_2_BYTES, &[1, 2, 0, 7]), Ok(vec![0x0102, 7]));
    assert_eq!(o(gl::_3_BYTES, &[1, 2, 3]), Ok(vec![0x010203]));
    assert_eq!(o(gl::_4_BYTES, &[1, 2, 3, 4]), Ok(vec![0x01020304]));
    assert_eq!(o(gl::DOUBLE, &[0; 8]), Err(GlError::InvalidEnum));
}

#[test]
fn compiled_client_data_replays_with_the_unpack_modes_of_compile_time() {
    let mut c = ctx();
    let store = PixelStore {
        alignment: 1,
        ..PixelStore::default()
    };
    c.new_list(1, gl::COMPILE).unwrap();
    c.command(move |c| {
        c.with_unpack(store, |c| {
            assert_eq!(c.unpack_store().alignment, 1);
            Ok(())
        })
    })
    .unwrap();
    c.end_list().unwrap();
    c.call_list(1);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.unpack_store().alignment, 4);
}

#[test]
fn list_base_between_begin_and_end_is_an_error() {
    let mut c = ctx();
    c.begin(gl::POINTS).unwrap();
    assert_eq!(c.list_base(3), Err(GlError::InvalidOperation));
    assert_eq!(c.gen_lists(1), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert_eq!(ints(&mut c, gl::LIST_BASE), [0]);
}
