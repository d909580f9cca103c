//! Unpack and pack with hand-computed values.
#![allow(clippy::unusual_byte_groupings, clippy::identity_op)] // bit fields written as the packed types lay them out

use super::*;
use crate::gl_enums as gl;
use crate::state::PixelMap;

fn store() -> PixelStore {
    PixelStore {
        alignment: 1,
        ..PixelStore::default()
    }
}

fn colors(p: Pixels) -> Vec<[f32; 4]> {
    match p {
        Pixels::Color(c) => c,
        other => panic!("not color: {other:?}"),
    }
}

fn close(a: [f32; 4], b: [f32; 4]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
}

fn unpack1(format: u32, ty: u32, data: &[u8]) -> [f32; 4] {
    colors(
        unpack(
            &store(),
            &PixelTransfer::default(),
            1,
            1,
            1,
            format,
            ty,
            data,
        )
        .unwrap(),
    )[0]
}

#[test]
fn integer_types_convert_per_table_2_9() {
    let t = PixelTransfer::default();
    assert!(close(
        unpack1(gl::RGBA, gl::UNSIGNED_BYTE, &[0, 51, 255, 102]),
        [0.0, 0.2, 1.0, 0.4]
    ));
    // Signed: (2c + 1) / 255: -128 -> -1 (clamped to 0), 127 -> 1, 25 -> 51/255 = 0.2.
    assert!(close(
        unpack1(gl::RGB, gl::BYTE, &[0x80, 127, 25]),
        [0.0, 1.0, 0.2, 1.0]
    ));
    let us: Vec<u8> = [13107u16, 65535, 0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert!(close(
        unpack1(gl::RGB, gl::UNSIGNED_SHORT, &us),
        [0.2, 1.0, 0.0, 1.0]
    ));
    // (2 * 6553 + 1) / 65535 = 0.2
    let s: Vec<u8> = [6553i16, -1, i16::MAX]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    let c = unpack1(gl::RGB, gl::SHORT, &s);
    assert!(close(c, [13107.0 / 65535.0, 0.0, 1.0, 1.0]), "{c:?}");
    let ui: Vec<u8> = [u32::MAX / 5, u32::MAX, 0]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert!(close(
        unpack1(gl::RGB, gl::UNSIGNED_INT, &ui),
        [0.2, 1.0, 0.0, 1.0]
    ));
    let si: Vec<u8> = [i32::MAX, 0, -5]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert!(close(
        unpack1(gl::RGB, gl::INT, &si),
        [1.0, 1.0 / 4294967295.0, 0.0, 1.0]
    ));
    let f: Vec<u8> = [0.25f32, 2.0, -1.0, 0.5]
        .iter()
        .flat_map(|v| v.to_ne_bytes())
        .collect();
    assert!(close(
        unpack1(gl::RGBA, gl::FLOAT, &f),
        [0.25, 1.0, 0.0, 0.5]
    ));
    // Missing components and luminance.
    assert!(close(
        unpack1(gl::RED, gl::UNSIGNED_BYTE, &[255]),
        [1.0, 0.0, 0.0, 1.0]
    ));
    assert!(close(
        unpack1(gl::GREEN, gl::UNSIGNED_BYTE, &[255]),
        [0.0, 1.0, 0.0, 1.0]
    ));
    assert!(close(
        unpack1(gl::BLUE, gl::UNSIGNED_BYTE, &[255]),
        [0.0, 0.0, 1.0, 1.0]
    ));
    assert!(close(
        unpack1(gl::ALPHA, gl::UNSIGNED_BYTE, &[51]),
        [0.0, 0.0, 0.0, 0.2]
    ));
    assert!(close(
        unpack1(gl::BGR, gl::UNSIGNED_BYTE, &[255, 51, 0]),
        [0.0, 0.2, 1.0, 1.0]
    ));
    assert!(close(
        unpack1(gl::BGRA, gl::UNSIGNED_BYTE, &[255, 51, 0, 102]),
        [0.0, 0.2, 1.0, 0.4]
    ));
    assert!(close(
        unpack1(gl::LUMINANCE, gl::UNSIGNED_BYTE, &[51]),
        [0.2, 0.2, 0.2, 1.0]
    ));
    assert!(close(
        unpack1(gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, &[51, 0]),
        [0.2, 0.2, 0.2, 0.0]
    ));
    let d = unpack(
        &store(),
        &t,
        2,
        1,
        1,
        gl::DEPTH_COMPONENT,
        gl::UNSIGNED_SHORT,
        &[0, 0, 255, 255],
    );
    assert_eq!(d, Ok(Pixels::Depth(vec![0.0, 1.0])));
}

#[test]
fn packed_types_convert_per_field() {
    // 3_3_2: R in bits 7..5, G 4..2, B 1..0: 0b101_010_11.
    let c = unpack1(gl::RGB, gl::UNSIGNED_BYTE_3_3_2, &[0b1010_1011]);
    assert!(close(c, [5.0 / 7.0, 2.0 / 7.0, 1.0, 1.0]), "{c:?}");
    // 2_3_3_REV: R in bits 2..0, G 5..3, B 7..6: 0b01_110_100.
    let c = unpack1(gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV, &[0b0111_0100]);
    assert!(close(c, [4.0 / 7.0, 6.0 / 7.0, 1.0 / 3.0, 1.0]), "{c:?}");
    let ne = |v: u16| v.to_ne_bytes();
    // 5_6_5: R 15..11 = 31, G 10..5 = 21, B 4..0 = 0.
    let c = unpack1(gl::RGB, gl::UNSIGNED_SHORT_5_6_5, &ne(0b11111_010101_00000));
    assert!(close(c, [1.0, 21.0 / 63.0, 0.0, 1.0]), "{c:?}");
    let c = unpack1(
        gl::RGB,
        gl::UNSIGNED_SHORT_5_6_5_REV,
        &ne(0b11111_010101_00000),
    );
    assert!(close(c, [0.0, 21.0 / 63.0, 1.0, 1.0]), "{c:?}");
    let c = unpack1(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4, &ne(0x3F05));
    assert!(close(c, [0.2, 1.0, 0.0, 1.0 / 3.0]), "{c:?}");
    let c = unpack1(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV, &ne(0x3F05));
    assert!(close(c, [1.0 / 3.0, 0.0, 1.0, 0.2]), "{c:?}");
    // BGRA with a 4-component type: the first field is blue.
    let c = unpack1(gl::BGRA, gl::UNSIGNED_SHORT_4_4_4_4, &ne(0x3F05));
    assert!(close(c, [0.0, 1.0, 0.2, 1.0 / 3.0]), "{c:?}");
    // 5_5_5_1: 0b10000_00001_11111_0.
    let c = unpack1(
        gl::RGBA,
        gl::UNSIGNED_SHORT_5_5_5_1,
        &ne(0b10000_00001_11111_0),
    );
    assert!(close(c, [16.0 / 31.0, 1.0 / 31.0, 1.0, 0.0]), "{c:?}");
    // 1_5_5_5_REV: A bit 15, B 14..10, G 9..5, R 4..0.
    let c = unpack1(
        gl::RGBA,
        gl::UNSIGNED_SHORT_1_5_5_5_REV,
        &ne(0b1_00000_11111_00001),
    );
    assert!(close(c, [1.0 / 31.0, 1.0, 0.0, 1.0]), "{c:?}");
    let c = unpack1(
        gl::RGBA,
        gl::UNSIGNED_INT_8_8_8_8,
        &0x00FF_3366u32.to_ne_bytes(),
    );
    assert!(close(c, [0.0, 1.0, 0.2, 0.4]), "{c:?}");
    let c = unpack1(
        gl::RGBA,
        gl::UNSIGNED_INT_8_8_8_8_REV,
        &0x00FF_3366u32.to_ne_bytes(),
    );
    assert!(close(c, [0.4, 0.2, 1.0, 0.0]), "{c:?}");
    // 8_8_8_8_REV is bytes R, G, B, A in memory on little-endian machines.
    if cfg!(target_endian = "little") {
        let c = unpack1(gl::BGRA, gl::UNSIGNED_INT_8_8_8_8_REV, &[255, 0, 51, 102]);
        assert!(close(c, [0.2, 0.0, 1.0, 0.4]), "{c:?}");
    }
    let v: u32 = (1023 << 22) | (341 << 12) | (0 << 2) | 2;
    let c = unpack1(gl::RGBA, gl::UNSIGNED_INT_10_10_10_2, &v.to_ne_bytes());
    assert!(close(c, [1.0, 341.0 / 1023.0, 0.0, 2.0 / 3.0]), "{c:?}");
    let v: u32 = (1 << 30) | (1023 << 20) | (0 << 10) | 341;
    let c = unpack1(gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV, &v.to_ne_bytes());
    assert!(close(c, [341.0 / 1023.0, 0.0, 1.0, 1.0 / 3.0]), "{c:?}");
}

#[test]
fn swap_bytes_reverses_each_element() {
    let s = PixelStore {
        swap_bytes: true,
        ..store()
    };
    let t = PixelTransfer::default();
    let mut us = 13107u16.to_ne_bytes().to_vec();
    us.reverse();
    let c = colors(unpack(&s, &t, 1, 1, 1, gl::RED, gl::UNSIGNED_SHORT, &us).unwrap());
    assert!(close(c[0], [0.2, 0.0, 0.0, 1.0]));
    let mut p = 0b11111_000000_00000u16.to_ne_bytes().to_vec();
    p.reverse();
    let c = colors(unpack(&s, &t, 1, 1, 1, gl::RGB, gl::UNSIGNED_SHORT_5_6_5, &p).unwrap());
    assert!(close(c[0], [1.0, 0.0, 0.0, 1.0]));
    let mut f = 0.5f32.to_ne_bytes().to_vec();
    f.reverse();
    let c = colors(unpack(&s, &t, 1, 1, 1, gl::ALPHA, gl::FLOAT, &f).unwrap());
    assert!(close(c[0], [0.0, 0.0, 0.0, 0.5]));
    // Bytes are not swapped.
    let c = colors(unpack(&s, &t, 2, 1, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &[0, 255]).unwrap());
    assert!(close(c[1], [1.0, 1.0, 1.0, 1.0]));
    // Packing swaps too.
    let mut out = [0u8; 2];
    pack(
        &s,
        &t,
        1,
        1,
        1,
        gl::RED,
        gl::UNSIGNED_SHORT,
        &Pixels::Color(vec![[0.2, 0.0, 0.0, 1.0]]),
        &mut out,
    )
    .unwrap();
    assert_eq!(out, us.as_slice());
}

#[test]
fn store_modes_select_the_groups() {
    let t = PixelTransfer::default();
    // A 5 x 4 luminance buffer with values 10 * row + col, read as a 2 x 2 image at
    // pixel 1 of row 2 with ROW_LENGTH 5 (alignment 1).
    let buf: Vec<u8> = (0..4)
        .flat_map(|r| (0..5).map(move |c| 10 * r + c))
        .collect();
    let s = PixelStore {
        row_length: 5,
        skip_rows: 2,
        skip_pixels: 1,
        ..store()
    };
    let c = colors(unpack(&s, &t, 2, 2, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &buf).unwrap());
    let got: Vec<u8> = c.iter().map(|p| (p[0] * 255.0).round() as u8).collect();
    assert_eq!(got, [21, 22, 31, 32]);
    assert_eq!(
        image_size(&s, 2, 2, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE),
        Ok(18)
    );
    // Alignment 4: rows of 3 RGB bytes... a 3-pixel luminance row takes 4 bytes.
    let s4 = PixelStore::default();
    let buf = [1u8, 2, 3, 99, 4, 5, 6];
    assert_eq!(
        image_size(&s4, 3, 2, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE),
        Ok(7)
    );
    let c = colors(unpack(&s4, &t, 3, 2, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &buf).unwrap());
    let got: Vec<u8> = c.iter().map(|p| (p[0] * 255.0).round() as u8).collect();
    assert_eq!(got, [1, 2, 3, 4, 5, 6]);
    // Alignment 8 with 2-byte elements: a 3-pixel row of shorts (6 bytes) takes 8.
    let s8 = PixelStore {
        alignment: 8,
        ..store()
    };
    assert_eq!(
        image_size(&s8, 3, 2, 1, gl::RED, gl::UNSIGNED_SHORT),
        Ok(14)
    );
    // Alignment smaller than the element: rows are not padded.
    let s2 = PixelStore {
        alignment: 2,
        ..store()
    };
    assert_eq!(image_size(&s2, 3, 2, 1, gl::RGB, gl::FLOAT), Ok(72));
    // 3D: IMAGE_HEIGHT 3 and SKIP_IMAGES 1 on 2 x 2 x 2.
    let s3 = PixelStore {
        image_height: 3,
        skip_images: 1,
        ..store()
    };
    let buf: Vec<u8> = (0..18).collect();
    assert_eq!(
        image_size(&s3, 2, 2, 2, gl::ALPHA, gl::UNSIGNED_BYTE),
        Ok(6 + 6 + 4)
    );
    let c = colors(unpack(&s3, &t, 2, 2, 2, gl::ALPHA, gl::UNSIGNED_BYTE, &buf).unwrap());
    let got: Vec<u8> = c.iter().map(|p| (p[3] * 255.0).round() as u8).collect();
    assert_eq!(got, [6, 7, 8, 9, 12, 13, 14, 15]);
    // Too short a buffer.
    assert_eq!(
        unpack(&s3, &t, 2, 2, 2, gl::ALPHA, gl::UNSIGNED_BYTE, &buf[..15]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(image_size(&store(), 0, 5, 1, gl::RGBA, gl::FLOAT), Ok(0));
    // More than an address space holds.
    let m = i32::MAX;
    assert_eq!(
        image_size(&store(), m, m, m, gl::RGBA, gl::FLOAT),
        Err(GlError::OutOfMemory)
    );
    let huge = PixelStore {
        skip_rows: m,
        row_length: m,
        skip_images: m,
        image_height: m,
        ..store()
    };
    assert_eq!(
        image_size(&huge, 1, 1, 1, gl::RGBA, gl::FLOAT),
        Err(GlError::OutOfMemory)
    );
}

#[test]
fn bitmaps_follow_bit_order_alignment_and_skips() {
    let s = store();
    // 10 pixels wide, 2 rows: each row 2 bytes (alignment 1).
    let data = [0b1000_0001, 0b1100_0000, 0b0000_0001, 0b0100_0000];
    let bits = unpack_bitmap(&s, 10, 2, &data).unwrap();
    let row = |r: usize| -> String {
        bits[r * 10..r * 10 + 10]
            .iter()
            .map(|&b| if b { '1' } else { '0' })
            .collect()
    };
    assert_eq!(row(0), "1000000111");
    assert_eq!(row(1), "0000000101");
    let lsb = PixelStore {
        lsb_first: true,
        ..s
    };
    let bits = unpack_bitmap(&lsb, 10, 2, &data).unwrap();
    let row = |r: usize| -> String {
        bits[r * 10..r * 10 + 10]
            .iter()
            .map(|&b| if b { '1' } else { '0' })
            .collect()
    };
    assert_eq!(row(0), "1000000100");
    assert_eq!(row(1), "1000000000");
    // Alignment 4: each row takes 4 bytes.
    let a4 = PixelStore::default();
    assert_eq!(
        image_size(&a4, 10, 2, 1, gl::COLOR_INDEX, gl::BITMAP),
        Ok(6)
    );
    let data = [0xFF, 0xC0, 0, 0, 0x80, 0x40];
    let bits = unpack_bitmap(&a4, 10, 2, &data).unwrap();
    assert_eq!(bits.iter().filter(|&&b| b).count(), 12);
    assert!(bits[10] && bits[19] && !bits[11]);
    // SKIP_PIXELS counts bits: skip 3, read 6 of the first byte and the next.
    let sk = PixelStore {
        skip_pixels: 3,
        skip_rows: 1,
        row_length: 16,
        ..s
    };
    let data = [0xFF, 0xFF, 0b0001_0101, 0b1000_0000];
    let bits = unpack_bitmap(&sk, 6, 1, &data).unwrap();
    assert_eq!(bits, [true, false, true, false, true, true]);
    assert_eq!(
        image_size(&sk, 6, 1, 1, gl::STENCIL_INDEX, gl::BITMAP),
        Ok(4)
    );
    // Stencil with BITMAP through unpack.
    let p = unpack(
        &s,
        &PixelTransfer::default(),
        3,
        1,
        1,
        gl::STENCIL_INDEX,
        gl::BITMAP,
        &[0b1010_0000],
    );
    assert_eq!(p, Ok(Pixels::Index(vec![1, 0, 1])));
}

#[test]
fn errors_per_spec() {
    let s = store();
    let t = PixelTransfer::default();
    let d = [0u8; 64];
    let u = |f, ty| unpack(&s, &t, 1, 1, 1, f, ty, &d).map(|_| ());
    assert_eq!(
        u(gl::TEXTURE_2D, gl::UNSIGNED_BYTE),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(u(gl::RGB, gl::TEXTURE_2D), Err(GlError::InvalidEnum));
    assert_eq!(u(gl::RGBA, gl::BITMAP), Err(GlError::InvalidEnum));
    assert_eq!(
        u(gl::RGBA, gl::UNSIGNED_SHORT_5_6_5),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        u(gl::BGR, gl::UNSIGNED_BYTE_3_3_2),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        u(gl::RGB, gl::UNSIGNED_INT_8_8_8_8),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        u(gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT_4_4_4_4),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        u(gl::COLOR_INDEX, gl::UNSIGNED_INT_8_8_8_8),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(u(gl::BGRA, gl::UNSIGNED_INT_8_8_8_8), Ok(()));
    assert_eq!(u(gl::RGB, gl::UNSIGNED_SHORT_5_6_5), Ok(()));
    assert_eq!(u(gl::COLOR_INDEX, gl::BITMAP), Ok(()));
    assert_eq!(
        unpack(&s, &t, -1, 1, 1, gl::RGB, gl::UNSIGNED_BYTE, &d),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        image_size(&s, 1, -1, 1, gl::RGB, gl::UNSIGNED_BYTE),
        Err(GlError::InvalidValue)
    );
    // Packing COLOR_INDEX in an RGBA context, or mismatched groups.
    let mut out = [0u8; 16];
    let px = Pixels::Color(vec![[0.0; 4]]);
    assert_eq!(
        pack(
            &s,
            &t,
            1,
            1,
            1,
            gl::COLOR_INDEX,
            gl::UNSIGNED_BYTE,
            &px,
            &mut out
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack(
            &s,
            &t,
            1,
            1,
            1,
            gl::DEPTH_COMPONENT,
            gl::FLOAT,
            &px,
            &mut out
        ),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        pack(&s, &t, 2, 1, 1, gl::RGBA, gl::FLOAT, &px, &mut out),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        pack(&s, &t, 2, 1, 1, gl::RGBA, gl::FLOAT, &px, &mut out[..3]),
        Err(GlError::InvalidValue)
    );
}

#[test]
fn scale_bias_and_maps() {
    let s = store();
    let mut t = PixelTransfer {
        scale: [2.0, 0.5, 1.0, 1.0],
        bias: [0.0, 0.1, -0.5, 0.0],
        ..Default::default()
    };
    let c = colors(unpack(&s, &t, 1, 1, 1, gl::RGB, gl::UNSIGNED_BYTE, &[51, 255, 255]).unwrap());
    assert!(close(c[0], [0.4, 0.6, 0.5, 1.0]), "{:?}", c[0]);
    // MAP_COLOR: R_TO_R of 2 entries inverts; the others of 1 entry (0) send all to 0
    // except A_TO_A, set to 3 entries.
    t.map_color = true;
    t.scale = [1.0; 4];
    t.bias = [0.0; 4];
    t.maps[PixelMap::RToR as usize] = vec![1.0, 0.0];
    t.maps[PixelMap::AToA as usize] = vec![0.0, 0.25, 0.75];
    let c = colors(
        unpack(
            &s,
            &t,
            2,
            1,
            1,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            &[0, 9, 9, 128, 255, 9, 9, 191],
        )
        .unwrap(),
    );
    // alpha 128/255 = 0.502 * 2 = 1.004 -> entry 1; 191/255 * 2 = 1.498 -> entry 1.
    assert!(close(c[0], [1.0, 0.0, 0.0, 0.25]), "{:?}", c[0]);
    assert!(close(c[1], [0.0, 0.0, 0.0, 0.25]), "{:?}", c[1]);
    // Depth scale and bias.
    let t = PixelTransfer {
        depth_scale: 0.5,
        depth_bias: 0.25,
        ..Default::default()
    };
    let d = unpack(
        &s,
        &t,
        2,
        1,
        1,
        gl::DEPTH_COMPONENT,
        gl::FLOAT,
        &[0.5f32.to_ne_bytes(), 3.0f32.to_ne_bytes()].concat(),
    );
    assert_eq!(d, Ok(Pixels::Depth(vec![0.5, 1.0])));
    // Indices: shift, offset; COLOR_INDEX through I_TO_* (masked to the map size).
    let mut t = PixelTransfer {
        index_shift: 1,
        index_offset: 1,
        ..Default::default()
    };
    t.maps[PixelMap::IToR as usize] = vec![0.0, 0.1, 0.2, 0.3];
    t.maps[PixelMap::IToA as usize] = vec![1.0, 0.5];
    // 1 -> 3 -> R 0.3, A 0.5; 3 -> 7 -> R 0.3 (7 & 3), A 0.5.
    let c = colors(unpack(&s, &t, 2, 1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &[1, 3]).unwrap());
    assert!(close(c[0], [0.3, 0.0, 0.0, 0.5]), "{:?}", c[0]);
    assert!(close(c[1], [0.3, 0.0, 0.0, 0.5]), "{:?}", c[1]);
    // Negative shift shifts right; stencil maps with MAP_STENCIL only.
    let mut t = PixelTransfer {
        index_shift: -2,
        index_offset: 0,
        ..Default::default()
    };
    let p = unpack(
        &s,
        &t,
        2,
        1,
        1,
        gl::STENCIL_INDEX,
        gl::UNSIGNED_BYTE,
        &[13, 255],
    );
    assert_eq!(p, Ok(Pixels::Index(vec![3, 63])));
    t.map_stencil = true;
    t.maps[PixelMap::SToS as usize] = vec![5.0, 6.0, 7.0, 8.0];
    let p = unpack(
        &s,
        &t,
        2,
        1,
        1,
        gl::STENCIL_INDEX,
        gl::UNSIGNED_BYTE,
        &[13, 255],
    );
    assert_eq!(p, Ok(Pixels::Index(vec![8, 8])));
}

#[test]
fn pack_every_type_by_hand() {
    let s = store();
    let t = PixelTransfer::default();
    let px = Pixels::Color(vec![[1.0, 0.2, 0.0, 0.4]]);
    let p = |format, ty, n: usize| {
        let mut out = vec![0xAAu8; n];
        pack(&s, &t, 1, 1, 1, format, ty, &px, &mut out).unwrap();
        out
    };
    assert_eq!(p(gl::RGBA, gl::UNSIGNED_BYTE, 4), [255, 51, 0, 102]);
    assert_eq!(p(gl::BGRA, gl::UNSIGNED_BYTE, 4), [0, 51, 255, 102]);
    assert_eq!(p(gl::BGR, gl::UNSIGNED_BYTE, 3), [0, 51, 255]);
    // Signed: ((255 f) - 1) / 2 rounded: 1 -> 127, 0.2 -> 25, 0 -> 0 (-0.5 rounds up).
    assert_eq!(p(gl::RGB, gl::BYTE, 3), [127, 25, 0]);
    // Luminance is R + G + B, clamped.
    assert_eq!(p(gl::LUMINANCE, gl::UNSIGNED_BYTE, 1), [255]);
    assert_eq!(p(gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, 2), [255, 102]);
    assert_eq!(p(gl::GREEN, gl::UNSIGNED_SHORT, 2), 13107u16.to_ne_bytes());
    assert_eq!(p(gl::ALPHA, gl::SHORT, 2), 13107i16.to_ne_bytes());
    assert_eq!(p(gl::RED, gl::UNSIGNED_INT, 4), u32::MAX.to_ne_bytes());
    assert_eq!(p(gl::RED, gl::INT, 4), i32::MAX.to_ne_bytes());
    assert_eq!(p(gl::BLUE, gl::FLOAT, 4), 0.0f32.to_ne_bytes());
    assert_eq!(p(gl::RGBA, gl::FLOAT, 16)[4..8], 0.2f32.to_ne_bytes());
    // Packed: 1.0 0.2 0.0 -> 3_3_2: 7, round(1.4) = 1, 0.
    assert_eq!(p(gl::RGB, gl::UNSIGNED_BYTE_3_3_2, 1), [0b111_001_00]);
    assert_eq!(p(gl::RGB, gl::UNSIGNED_BYTE_2_3_3_REV, 1), [0b00_001_111]);
    assert_eq!(
        p(gl::RGB, gl::UNSIGNED_SHORT_5_6_5, 2),
        (31u16 << 11 | 13 << 5).to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV, 2),
        (31u16 | 13 << 5).to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4, 2),
        0xF306u16.to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_SHORT_4_4_4_4_REV, 2),
        0x603Fu16.to_ne_bytes()
    );
    assert_eq!(
        p(gl::BGRA, gl::UNSIGNED_SHORT_4_4_4_4, 2),
        0x03F6u16.to_ne_bytes()
    );
    // 5_5_5_1: R 31, G round(6.2) = 6, B 0, A round(0.4) = 0.
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_SHORT_5_5_5_1, 2),
        (31u16 << 11 | 6 << 6).to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_SHORT_1_5_5_5_REV, 2),
        (31u16 | 6 << 5).to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_INT_8_8_8_8, 4),
        0xFF33_0066u32.to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_INT_8_8_8_8_REV, 4),
        0x6600_33FFu32.to_ne_bytes()
    );
    // 10_10_10_2: 1023, round(204.6) = 205, 0, round(1.2) = 1.
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_INT_10_10_10_2, 4),
        (1023u32 << 22 | 205 << 12 | 1).to_ne_bytes()
    );
    assert_eq!(
        p(gl::RGBA, gl::UNSIGNED_INT_2_10_10_10_REV, 4),
        (1023u32 | 205 << 10 | 1 << 30).to_ne_bytes()
    );
    // Depth and stencil.
    let mut out = [0u8; 4];
    pack(
        &s,
        &t,
        2,
        1,
        1,
        gl::DEPTH_COMPONENT,
        gl::UNSIGNED_SHORT,
        &Pixels::Depth(vec![1.0, 0.2]),
        &mut out,
    )
    .unwrap();
    assert_eq!(out[2..], 13107u16.to_ne_bytes());
    let t2 = PixelTransfer {
        index_offset: 256 + 3,
        ..Default::default()
    };
    let mut out = [0u8; 2];
    pack(
        &s,
        &t2,
        2,
        1,
        1,
        gl::STENCIL_INDEX,
        gl::UNSIGNED_BYTE,
        &Pixels::Index(vec![1, 2]),
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [4, 5]);
    // Stencil as a bitmap, LSB first, keeping the other bits.
    let lsb = PixelStore {
        lsb_first: true,
        skip_pixels: 1,
        ..s
    };
    let mut out = [0b1000_0000u8];
    pack(
        &lsb,
        &t,
        3,
        1,
        1,
        gl::STENCIL_INDEX,
        gl::BITMAP,
        &Pixels::Index(vec![1, 0, 3]),
        &mut out,
    )
    .unwrap();
    assert_eq!(out, [0b1000_1010]);
}

#[test]
fn pack_keeps_the_bytes_between_groups_and_round_trips() {
    let s = PixelStore {
        row_length: 3,
        skip_pixels: 1,
        skip_rows: 1,
        alignment: 4,
        ..PixelStore::default()
    };
    let t = PixelTransfer::default();
    let px = Pixels::Color(vec![[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]]);
    let n = image_size(&s, 1, 2, 1, gl::RGB, gl::UNSIGNED_BYTE).unwrap();
    // Rows of 9 bytes padded to 12; skip one row and one pixel.
    assert_eq!(n, 12 + 3 + 12 + 3);
    let mut out = vec![7u8; n];
    pack(&s, &t, 1, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, &px, &mut out).unwrap();
    assert_eq!(out[..15], [7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7]);
    assert_eq!(out[15..18], [255, 0, 0]);
    assert_eq!(out[27..30], [0, 255, 0]);
    assert_eq!(
        unpack(&s, &t, 1, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, &out),
        Ok(px)
    );
    // Every color type round-trips exact values.
    // (Signed types have no exact 0: (2c + 1) / (2^b - 1).)
    for ty in [
        gl::UNSIGNED_BYTE,
        gl::UNSIGNED_SHORT,
        gl::UNSIGNED_INT,
        gl::FLOAT,
        gl::UNSIGNED_SHORT_4_4_4_4,
        gl::UNSIGNED_INT_10_10_10_2,
    ] {
        let px = Pixels::Color(vec![[1.0, 0.0, 1.0, 1.0], [0.0, 1.0, 0.0, 0.0]]);
        let n = image_size(&s, 2, 1, 1, gl::RGBA, ty).unwrap();
        let mut out = vec![0u8; n];
        pack(&s, &t, 2, 1, 1, gl::RGBA, ty, &px, &mut out).unwrap();
        assert_eq!(
            unpack(&s, &t, 2, 1, 1, gl::RGBA, ty, &out),
            Ok(px),
            "type {ty:#x}"
        );
    }
    for ty in [gl::BYTE, gl::SHORT, gl::INT] {
        let px = Pixels::Color(vec![[1.0, 0.0, 1.0, 1.0], [0.0, 1.0, 0.0, 0.0]]);
        let mut out = vec![0u8; image_size(&s, 2, 1, 1, gl::RGBA, ty).unwrap()];
        pack(&s, &t, 2, 1, 1, gl::RGBA, ty, &px, &mut out).unwrap();
        let back = colors(unpack(&s, &t, 2, 1, 1, gl::RGBA, ty, &out).unwrap());
        assert!(
            back[0][0] == 1.0 && back[0][1] < 0.004 && back[1][1] == 1.0,
            "type {ty:#x}: {back:?}"
        );
    }
}
