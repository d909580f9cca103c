//! Vertex arrays: decoding of every type and size, the array commands' errors and state,
//! buffer objects, the client attribute stack, and drawing equal to immediate mode.

use super::*;
use crate::context::{Context, ContextConfig};
use crate::state::arrays::{self as a, ArrayPointer, component, element};

fn ctx(n: u32) -> Context {
    Context::new(ContextConfig::new(n, n))
}

fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    c.get(pname).unwrap().to_ints()
}

fn bytes_of<T: Copy, const N: usize>(v: [T; N], f: impl Fn(T) -> Vec<u8>) -> Vec<u8> {
    v.into_iter().flat_map(f).collect()
}

#[test]
fn components_of_every_type_raw_and_normalized() {
    // (type, bytes of the value, raw value, normalized value by table 2.9)
    let cases: Vec<(u32, Vec<u8>, f32, f32)> = vec![
        (gl::BYTE, vec![0x80], -128.0, -1.0),
        (gl::BYTE, vec![127], 127.0, 1.0),
        (gl::UNSIGNED_BYTE, vec![255], 255.0, 1.0),
        (gl::UNSIGNED_BYTE, vec![51], 51.0, 0.2),
        (
            gl::SHORT,
            (-32768i16).to_ne_bytes().to_vec(),
            -32768.0,
            -1.0,
        ),
        (gl::SHORT, 32767i16.to_ne_bytes().to_vec(), 32767.0, 1.0),
        (
            gl::UNSIGNED_SHORT,
            65535u16.to_ne_bytes().to_vec(),
            65535.0,
            1.0,
        ),
        (
            gl::INT,
            i32::MIN.to_ne_bytes().to_vec(),
            i32::MIN as f32,
            -1.0,
        ),
        (
            gl::INT,
            7i32.to_ne_bytes().to_vec(),
            7.0,
            (15.0 / 4294967295.0) as f32,
        ),
        (
            gl::UNSIGNED_INT,
            u32::MAX.to_ne_bytes().to_vec(),
            u32::MAX as f32,
            1.0,
        ),
        (gl::FLOAT, 0.25f32.to_ne_bytes().to_vec(), 0.25, 0.25),
        (gl::DOUBLE, (-2.5f64).to_ne_bytes().to_vec(), -2.5, -2.5),
    ];
    for (ty, b, raw, norm) in cases {
        assert_eq!(component(&b, 0, ty, false), Some(raw), "type {ty:#x}");
        let n = component(&b, 0, ty, true).unwrap();
        assert!((n - norm).abs() < 1e-6, "type {ty:#x}: {n} != {norm}");
        // One byte short, or past the end: nothing (never a panic).
        assert_eq!(component(&b[..b.len() - 1], 0, ty, false), None);
        assert_eq!(component(&b, usize::MAX, ty, false), None);
    }
    assert_eq!(component(&[0; 8], 0, gl::BITMAP, false), None);
    // Unaligned reads.
    let mut b = vec![0u8];
    b.extend(1.5f32.to_ne_bytes());
    assert_eq!(component(&b, 1, gl::FLOAT, false), Some(1.5));
}

#[test]
fn elements_of_every_size_with_stride_and_defaults() {
    for ty in [gl::SHORT, gl::INT, gl::FLOAT, gl::DOUBLE] {
        for size in 1..=4 {
            let n = a::type_size(ty).unwrap();
            // Two elements with a stride of one element plus 3 padding bytes.
            let stride = size as usize * n + 3;
            let mut bytes = vec![0xAAu8; 2 * stride];
            for e in 0..2 {
                for k in 0..size as usize {
                    let v = (10 * e + k + 1) as i32;
                    let enc = match ty {
                        gl::SHORT => (v as i16).to_ne_bytes().to_vec(),
                        gl::INT => v.to_ne_bytes().to_vec(),
                        gl::FLOAT => (v as f32).to_ne_bytes().to_vec(),
                        _ => (v as f64).to_ne_bytes().to_vec(),
                    };
                    let at = e * stride + k * n;
                    bytes[at..at + n].copy_from_slice(&enc);
                }
            }
            let p = ArrayPointer {
                enabled: true,
                size,
                ty,
                stride: stride as i32,
                pointer: 1,
                buffer: 0,
            };
            let fill = [0.0, 0.0, 0.0, 1.0];
            let mut want = fill;
            for (k, w) in want.iter_mut().enumerate().take(size as usize) {
                *w = (10 + k + 1) as f32;
            }
            assert_eq!(element(&bytes, &p, 1, false, fill), Some(want));
            assert_eq!(element(&bytes, &p, 2, false, fill), None);
            // Stride 0: tightly packed.
            let packed = ArrayPointer { stride: 0, ..p };
            assert_eq!(packed.effective_stride(), size as usize * n);
            assert_eq!(packed.extent(3), Some(4 * size as usize * n));
        }
    }
}

#[test]
fn decode_indices_of_each_type() {
    assert_eq!(a::decode_indices(gl::UNSIGNED_BYTE, &[3, 255]), [3, 255]);
    let s = bytes_of([7u16, 65535], |v| v.to_ne_bytes().to_vec());
    assert_eq!(a::decode_indices(gl::UNSIGNED_SHORT, &s), [7, 65535]);
    let i = bytes_of([9u32, 70000], |v| v.to_ne_bytes().to_vec());
    assert_eq!(a::decode_indices(gl::UNSIGNED_INT, &i), [9, 70000]);
}

#[test]
fn pointer_errors_follow_table_2_4() {
    let mut c = ctx(4);
    use GlError::{InvalidEnum, InvalidValue};
    assert_eq!(
        c.array_pointer(a::VERTEX, 1, gl::FLOAT, 0, 8),
        Err(InvalidValue)
    );
    assert_eq!(
        c.array_pointer(a::VERTEX, 5, gl::FLOAT, 0, 8),
        Err(InvalidValue)
    );
    assert_eq!(
        c.array_pointer(a::VERTEX, 3, gl::FLOAT, -1, 8),
        Err(InvalidValue)
    );
    assert_eq!(
        c.array_pointer(a::VERTEX, 3, gl::BYTE, 0, 8),
        Err(InvalidEnum)
    );
    assert_eq!(
        c.array_pointer(a::VERTEX, 3, gl::UNSIGNED_SHORT, 0, 8),
        Err(InvalidEnum)
    );
    assert_eq!(
        c.array_pointer(a::NORMAL, 3, gl::UNSIGNED_BYTE, 0, 8),
        Err(InvalidEnum)
    );
    assert_eq!(
        c.array_pointer(a::COLOR, 2, gl::FLOAT, 0, 8),
        Err(InvalidValue)
    );
    assert_eq!(
        c.array_pointer(a::SECONDARY, 4, gl::FLOAT, 0, 8),
        Err(InvalidValue)
    );
    assert_eq!(c.array_pointer(a::FOG, 1, gl::INT, 0, 8), Err(InvalidEnum));
    assert_eq!(
        c.array_pointer(a::INDEX, 1, gl::BYTE, 0, 8),
        Err(InvalidEnum)
    );
    assert_eq!(
        c.array_pointer(a::TEX0, 0, gl::FLOAT, 0, 8),
        Err(InvalidValue)
    );
    // Failed calls change nothing.
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_SIZE), [4]);
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_TYPE), [gl::FLOAT as i32]);
    // Every allowed combination is accepted and queryable.
    for k in 0..a::ARRAY_COUNT {
        let (sizes, types) = a::allowed(k);
        for &s in sizes {
            for &t in types {
                c.array_pointer(k, s, t, 12, 16).unwrap();
            }
        }
    }
    c.client_active_texture(gl::TEXTURE2).unwrap();
    c.array_pointer(c.client_tex_array(), 2, gl::SHORT, 6, 40)
        .unwrap();
    assert_eq!(ints(&mut c, gl::TEXTURE_COORD_ARRAY_SIZE), [2]);
    assert_eq!(ints(&mut c, gl::TEXTURE_COORD_ARRAY_STRIDE), [6]);
    assert_eq!(c.get_pointer(gl::TEXTURE_COORD_ARRAY_POINTER), Ok(40));
    c.client_active_texture(gl::TEXTURE0).unwrap();
    assert_eq!(ints(&mut c, gl::TEXTURE_COORD_ARRAY_SIZE), [4]);
    assert_eq!(c.get_pointer(gl::TEXTURE_COORD_ARRAY_POINTER), Ok(16));
    assert_eq!(c.get_pointer(gl::TEXTURE_2D), Err(InvalidEnum));
}

#[test]
fn client_state_enables_and_queries() {
    let mut c = ctx(4);
    for cap in [
        gl::VERTEX_ARRAY,
        gl::NORMAL_ARRAY,
        gl::COLOR_ARRAY,
        gl::INDEX_ARRAY,
        gl::TEXTURE_COORD_ARRAY,
        gl::EDGE_FLAG_ARRAY,
        gl::SECONDARY_COLOR_ARRAY,
        gl::FOG_COORDINATE_ARRAY,
    ] {
        assert_eq!(c.is_enabled(cap), Ok(false));
        c.set_client_state(cap, true).unwrap();
        assert_eq!(c.is_enabled(cap), Ok(true));
        assert_eq!(c.get(cap).unwrap().to_bools(), [true]);
    }
    // Texture coordinate arrays are per client active unit.
    c.client_active_texture(gl::TEXTURE1).unwrap();
    assert_eq!(c.is_enabled(gl::TEXTURE_COORD_ARRAY), Ok(false));
    assert_eq!(
        c.set_client_state(gl::LIGHTING, true),
        Err(GlError::InvalidEnum)
    );
}

#[test]
fn interleaved_arrays_set_pointers_strides_and_enables() {
    let mut c = ctx(4);
    c.set_client_state(gl::EDGE_FLAG_ARRAY, true).unwrap();
    c.set_client_state(gl::INDEX_ARRAY, true).unwrap();
    c.set_client_state(gl::NORMAL_ARRAY, true).unwrap();
    c.interleaved_arrays(gl::T2F_C4UB_V3F, 0, 1000).unwrap();
    let tex = c.array(a::TEX0).unwrap();
    let col = c.array(a::COLOR).unwrap();
    let v = c.array(a::VERTEX).unwrap();
    assert_eq!(
        (tex.size, tex.pointer, tex.stride, tex.enabled),
        (2, 1000, 24, true)
    );
    assert_eq!(
        (col.size, col.ty, col.pointer),
        (4, gl::UNSIGNED_BYTE, 1008)
    );
    assert_eq!((v.size, v.pointer, v.enabled), (3, 1012, true));
    for cap in [gl::EDGE_FLAG_ARRAY, gl::INDEX_ARRAY, gl::NORMAL_ARRAY] {
        assert_eq!(c.is_enabled(cap), Ok(false));
    }
    c.interleaved_arrays(gl::T4F_C4F_N3F_V4F, 100, 0).unwrap();
    let n = c.array(a::NORMAL).unwrap();
    assert_eq!((n.pointer, n.stride, n.enabled), (32, 100, true));
    assert_eq!(c.array(a::VERTEX).unwrap().pointer, 44);
    assert_eq!(c.array(a::VERTEX).unwrap().size, 4);
    c.interleaved_arrays(gl::V2F, 0, 0).unwrap();
    for cap in [gl::TEXTURE_COORD_ARRAY, gl::COLOR_ARRAY, gl::NORMAL_ARRAY] {
        assert_eq!(c.is_enabled(cap), Ok(false));
    }
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_STRIDE), [8]);
    assert_eq!(
        c.interleaved_arrays(gl::FLOAT, 0, 0),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.interleaved_arrays(gl::V3F, -4, 0),
        Err(GlError::InvalidValue)
    );
    // Every format's element size is where its vertex ends.
    for f in 0x2A20..=0x2A2D {
        let l = a::interleaved(f).unwrap();
        assert_eq!(l.pv + l.vertex as usize * 4, l.size, "format {f:#x}");
    }
}

#[test]
fn buffer_objects() {
    let mut c = ctx(4);
    use GlError::{InvalidEnum, InvalidOperation, InvalidValue};
    let names = c.gen_buffers(3).unwrap();
    assert_eq!(names, [1, 2, 3]);
    assert_eq!(c.gen_buffers(-1), Err(InvalidValue));
    assert!(!c.is_buffer(1));
    assert_eq!(
        c.buffer_data(gl::ARRAY_BUFFER, 4, None, gl::STATIC_DRAW),
        Err(InvalidOperation)
    );
    c.bind_buffer(gl::ARRAY_BUFFER, 2).unwrap();
    assert!(c.is_buffer(2));
    assert_eq!(c.bind_buffer(gl::TEXTURE_2D, 2), Err(InvalidEnum));
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_SIZE),
        Ok(0)
    );
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_USAGE),
        Ok(gl::STATIC_DRAW as i64)
    );
    c.buffer_data(
        gl::ARRAY_BUFFER,
        8,
        Some(&[1, 2, 3, 4, 5, 6, 7, 8]),
        gl::DYNAMIC_DRAW,
    )
    .unwrap();
    assert_eq!(
        c.buffer_data(gl::ARRAY_BUFFER, -1, None, gl::STATIC_DRAW),
        Err(InvalidValue)
    );
    assert_eq!(
        c.buffer_data(gl::ARRAY_BUFFER, 1, None, gl::FLOAT),
        Err(InvalidEnum)
    );
    c.buffer_sub_data(gl::ARRAY_BUFFER, 6, &[70, 80]).unwrap();
    assert_eq!(
        c.buffer_sub_data(gl::ARRAY_BUFFER, 7, &[0, 0]),
        Err(InvalidValue)
    );
    assert_eq!(
        c.buffer_sub_data(gl::ARRAY_BUFFER, -1, &[0]),
        Err(InvalidValue)
    );
    let mut out = [0u8; 3];
    c.get_buffer_sub_data(gl::ARRAY_BUFFER, 5, &mut out)
        .unwrap();
    assert_eq!(out, [6, 70, 80]);
    // Mapping.
    assert_eq!(
        c.map_buffer(gl::ARRAY_BUFFER, gl::FLOAT).err(),
        Some(InvalidEnum)
    );
    let p = {
        let m = c.map_buffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY).unwrap();
        m[0] = 100;
        m.as_ptr()
    };
    assert_eq!(
        c.map_buffer(gl::ARRAY_BUFFER, gl::READ_ONLY).err(),
        Some(InvalidOperation)
    );
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_MAPPED),
        Ok(1)
    );
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_ACCESS),
        Ok(gl::WRITE_ONLY as i64)
    );
    assert_eq!(
        c.map_pointer(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER),
        Ok(Some(p as *mut u8))
    );
    assert_eq!(
        c.buffer_sub_data(gl::ARRAY_BUFFER, 0, &[1]),
        Err(InvalidOperation)
    );
    assert_eq!(
        c.get_buffer_sub_data(gl::ARRAY_BUFFER, 0, &mut out),
        Err(InvalidOperation)
    );
    // Drawing from a mapped buffer is an error.
    c.array_pointer(a::VERTEX, 2, gl::FLOAT, 0, 0).unwrap();
    c.set_client_state(gl::VERTEX_ARRAY, true).unwrap();
    assert_eq!(c.draw_arrays(gl::POINTS, 0, 1), Err(InvalidOperation));
    assert_eq!(c.unmap_buffer(gl::ARRAY_BUFFER), Ok(true));
    assert_eq!(c.unmap_buffer(gl::ARRAY_BUFFER), Err(InvalidOperation));
    assert_eq!(
        c.map_pointer(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER),
        Ok(None)
    );
    assert_eq!(c.buffer_bytes(2)[0], 100);
    assert_eq!(c.draw_arrays(gl::POINTS, 0, 1), Ok(()));
    // Out of the buffer: an error, no read past it.
    assert_eq!(c.draw_arrays(gl::POINTS, 0, 2), Err(InvalidOperation));
    // Deleting resets every binding to it, the arrays' included.
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_BUFFER_BINDING), [2]);
    c.delete_buffers(&[2, 0, 99]);
    assert!(!c.is_buffer(2));
    assert_eq!(ints(&mut c, gl::ARRAY_BUFFER_BINDING), [0]);
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_BUFFER_BINDING), [0]);
    assert_eq!(
        c.get_buffer_parameter(gl::ARRAY_BUFFER, gl::BUFFER_SIZE),
        Err(InvalidOperation)
    );
    // The freed name is handed out again; 1 and 3 are still reserved.
    assert_eq!(c.gen_buffers(2).unwrap(), [2, 4]);
}

#[test]
fn client_attrib_stack() {
    let mut c = ctx(4);
    assert_eq!(ints(&mut c, gl::MAX_CLIENT_ATTRIB_STACK_DEPTH), [16]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1).unwrap();
    c.array_pointer(a::VERTEX, 2, gl::SHORT, 4, 64).unwrap();
    c.bind_buffer(gl::ARRAY_BUFFER, 5).unwrap();
    c.push_client_attrib(gl::CLIENT_ALL_ATTRIB_BITS).unwrap();
    assert_eq!(ints(&mut c, gl::CLIENT_ATTRIB_STACK_DEPTH), [1]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 8).unwrap();
    c.pixel_store(gl::PACK_ALIGNMENT, 2).unwrap();
    c.set_client_state(gl::VERTEX_ARRAY, true).unwrap();
    c.array_pointer(a::VERTEX, 4, gl::FLOAT, 0, 0).unwrap();
    c.client_active_texture(gl::TEXTURE3).unwrap();
    c.bind_buffer(gl::ARRAY_BUFFER, 0).unwrap();
    c.pop_client_attrib().unwrap();
    assert_eq!(ints(&mut c, gl::UNPACK_ALIGNMENT), [1]);
    assert_eq!(ints(&mut c, gl::PACK_ALIGNMENT), [4]);
    assert_eq!(c.is_enabled(gl::VERTEX_ARRAY), Ok(false));
    assert_eq!(ints(&mut c, gl::VERTEX_ARRAY_SIZE), [2]);
    assert_eq!(c.get_pointer(gl::VERTEX_ARRAY_POINTER), Ok(64));
    assert_eq!(
        ints(&mut c, gl::CLIENT_ACTIVE_TEXTURE),
        [gl::TEXTURE0 as i32]
    );
    assert_eq!(ints(&mut c, gl::ARRAY_BUFFER_BINDING), [5]);
    // One group at a time.
    c.push_client_attrib(gl::CLIENT_PIXEL_STORE_BIT).unwrap();
    c.pixel_store(gl::UNPACK_ALIGNMENT, 2).unwrap();
    c.set_client_state(gl::COLOR_ARRAY, true).unwrap();
    c.pop_client_attrib().unwrap();
    assert_eq!(ints(&mut c, gl::UNPACK_ALIGNMENT), [1]);
    assert_eq!(c.is_enabled(gl::COLOR_ARRAY), Ok(true));
    // 16 deep.
    for _ in 0..16 {
        c.push_client_attrib(gl::CLIENT_VERTEX_ARRAY_BIT).unwrap();
    }
    assert_eq!(c.push_client_attrib(0), Err(GlError::StackOverflow));
    for _ in 0..16 {
        c.pop_client_attrib().unwrap();
    }
    assert_eq!(c.pop_client_attrib(), Err(GlError::StackUnderflow));
}

/// A lit, colored, two-sided scene of triangles drawn from arrays equals, pixel for pixel,
/// the same geometry in glBegin/glEnd.
#[test]
fn drawing_from_arrays_equals_immediate_mode() {
    let pos: [[f32; 3]; 6] = [
        [-0.9, -0.9, 0.0],
        [0.8, -0.7, 0.3],
        [0.0, 0.9, -0.2],
        [-0.5, 0.2, 0.5],
        [0.9, 0.1, 0.1],
        [0.1, -0.8, -0.4],
    ];
    let col: [[u8; 4]; 6] = [
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255, 255, 0, 255],
        [0, 255, 255, 255],
        [255, 0, 255, 255],
    ];
    let nrm: [[i16; 3]; 6] = [
        [0, 0, 32767],
        [10000, 0, 30000],
        [0, 12000, 30000],
        [-9000, 0, 30000],
        [0, -9000, 30000],
        [5000, 5000, 30000],
    ];
    let indices: [u32; 6] = [0, 1, 2, 3, 4, 5];
    let setup = |c: &mut Context| {
        c.enable(gl::LIGHTING).unwrap();
        c.enable(gl::LIGHT0).unwrap();
        c.enable(gl::COLOR_MATERIAL).unwrap();
        c.enable(gl::DEPTH_TEST).unwrap();
        c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
            .unwrap();
    };
    // Immediate mode.
    let mut imm = ctx(32);
    setup(&mut imm);
    imm.begin(gl::TRIANGLES).unwrap();
    for k in 0..6 {
        let cc = col[k].map(|v| v as f32 / 255.0);
        imm.color4f(cc[0], cc[1], cc[2], cc[3]);
        let n = nrm[k].map(|v| (2.0 * v as f32 + 1.0) / 65535.0);
        imm.normal3f(n[0], n[1], n[2]);
        imm.vertex4f(pos[k][0], pos[k][1], pos[k][2], 1.0);
    }
    imm.end().unwrap();
    // Arrays from client bytes (as src/ffi passes them), then from buffer objects.
    let pos_b: Vec<u8> = pos.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect();
    let col_b: Vec<u8> = col.iter().flatten().copied().collect();
    let nrm_b: Vec<u8> = nrm.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect();
    let mut arr = ctx(32);
    setup(&mut arr);
    arr.array_pointer(a::VERTEX, 3, gl::FLOAT, 0, 1).unwrap();
    arr.array_pointer(a::COLOR, 4, gl::UNSIGNED_BYTE, 0, 1)
        .unwrap();
    arr.array_pointer(a::NORMAL, 3, gl::SHORT, 0, 1).unwrap();
    for cap in [gl::VERTEX_ARRAY, gl::COLOR_ARRAY, gl::NORMAL_ARRAY] {
        arr.set_client_state(cap, true).unwrap();
    }
    let mut mem = ClientMemory::default();
    mem.arrays[a::VERTEX] = Some(&pos_b);
    mem.arrays[a::COLOR] = Some(&col_b);
    mem.arrays[a::NORMAL] = Some(&nrm_b);
    let e = arr.decode_elements(Indices::List(&indices), &mem).unwrap();
    arr.draw_elements_decoded(gl::TRIANGLES, &e).unwrap();
    let mut vbo = ctx(32);
    setup(&mut vbo);
    vbo.bind_buffer(gl::ARRAY_BUFFER, 1).unwrap();
    let all: Vec<u8> = [&pos_b[..], &col_b, &nrm_b].concat();
    vbo.buffer_data(
        gl::ARRAY_BUFFER,
        all.len() as isize,
        Some(&all),
        gl::STATIC_DRAW,
    )
    .unwrap();
    vbo.array_pointer(a::VERTEX, 3, gl::FLOAT, 0, 0).unwrap();
    vbo.array_pointer(a::COLOR, 4, gl::UNSIGNED_BYTE, 0, pos_b.len())
        .unwrap();
    vbo.array_pointer(a::NORMAL, 3, gl::SHORT, 0, pos_b.len() + col_b.len())
        .unwrap();
    vbo.bind_buffer(gl::ARRAY_BUFFER, 0).unwrap();
    for cap in [gl::VERTEX_ARRAY, gl::COLOR_ARRAY, gl::NORMAL_ARRAY] {
        vbo.set_client_state(cap, true).unwrap();
    }
    vbo.draw_arrays(gl::TRIANGLES, 0, 6).unwrap();
    let want: Vec<[u8; 4]> = (0..32)
        .flat_map(|y| imm.framebuffer().color_row(y).to_vec())
        .collect();
    assert!(
        want.iter()
            .filter(|p| **p != [0, 0, 0, 255] && **p != [0; 4])
            .count()
            > 100
    );
    for c in [&mut arr, &mut vbo] {
        let got: Vec<[u8; 4]> = (0..32)
            .flat_map(|y| c.framebuffer().color_row(y).to_vec())
            .collect();
        assert_eq!(got, want);
    }
    // The current attributes are the last element's, as after immediate mode.
    assert_eq!(vbo.current().color, imm.current().color);
    assert_eq!(vbo.current().normal, imm.current().normal);
}

/// A display list compiles the array elements of compile time.
#[test]
fn lists_keep_the_elements_of_compile_time() {
    let mut c = ctx(8);
    c.bind_buffer(gl::ARRAY_BUFFER, 1).unwrap();
    let colors: Vec<u8> = [0.5f32, 0.25, 1.0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    c.buffer_data(gl::ARRAY_BUFFER, 12, Some(&colors), gl::STATIC_DRAW)
        .unwrap();
    c.array_pointer(a::COLOR, 3, gl::FLOAT, 0, 0).unwrap();
    c.set_client_state(gl::COLOR_ARRAY, true).unwrap();
    c.new_list(1, gl::COMPILE).unwrap();
    let e = c
        .decode_elements(Indices::Range(0, 1), &ClientMemory::default())
        .unwrap();
    c.command(move |c| c.array_elements(&e)).unwrap();
    c.end_list().unwrap();
    assert_eq!(c.current().color, glam::Vec4::ONE);
    c.buffer_sub_data(gl::ARRAY_BUFFER, 0, &[0; 12]).unwrap();
    c.set_client_state(gl::COLOR_ARRAY, false).unwrap();
    c.call_list(1);
    assert_eq!(c.current().color, glam::Vec4::new(0.5, 0.25, 1.0, 1.0));
}

#[test]
fn client_extents_cover_the_referenced_elements() {
    let mut c = ctx(4);
    c.array_pointer(a::VERTEX, 3, gl::FLOAT, 20, 1000).unwrap();
    c.array_pointer(a::COLOR, 4, gl::UNSIGNED_BYTE, 0, 0)
        .unwrap();
    c.set_client_state(gl::VERTEX_ARRAY, true).unwrap();
    c.set_client_state(gl::COLOR_ARRAY, true).unwrap();
    let e = c.client_extents(Some(4));
    assert_eq!(e[a::VERTEX], Some((1000, 4 * 20 + 12)));
    // A null pointer, a disabled array, no indices: nothing to read.
    assert_eq!(e[a::COLOR], None);
    assert_eq!(e[a::NORMAL], None);
    assert_eq!(c.client_extents(None)[a::VERTEX], None);
    // Indices no memory can hold: the extent overflows, or passes isize::MAX bytes.
    assert_eq!(c.client_extents(Some(usize::MAX / 8))[a::VERTEX], None);
    assert_eq!(
        c.client_extents(Some(isize::MAX as usize / 20 + 1))[a::VERTEX],
        None
    );
}

#[test]
fn drawing_errors() {
    let mut c = ctx(4);
    assert_eq!(
        c.draw_arrays(gl::TRIANGLES, 0, -1),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.draw_arrays(gl::TRIANGLES, -1, 3),
        Err(GlError::InvalidValue)
    );
    assert_eq!(c.draw_arrays(0x20, 0, 3), Err(GlError::InvalidEnum));
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.draw_arrays(gl::POINTS, 0, 1),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    // No arrays enabled: nothing is drawn, no error.
    assert_eq!(c.draw_arrays(gl::POINTS, 0, 1000), Ok(()));
    c.bind_buffer(gl::ELEMENT_ARRAY_BUFFER, 3).unwrap();
    c.buffer_data(
        gl::ELEMENT_ARRAY_BUFFER,
        4,
        Some(&[1, 0, 2, 0]),
        gl::STATIC_DRAW,
    )
    .unwrap();
    assert_eq!(
        c.buffer_indices(gl::UNSIGNED_SHORT, 0, 2),
        Ok(Some(vec![1, 2]))
    );
    assert_eq!(
        c.buffer_indices(gl::UNSIGNED_BYTE, 1, 3),
        Ok(Some(vec![0, 2, 0]))
    );
    assert_eq!(
        c.buffer_indices(gl::UNSIGNED_SHORT, 2, 2),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.buffer_indices(gl::UNSIGNED_BYTE, usize::MAX, 2),
        Err(GlError::InvalidOperation)
    );
}
