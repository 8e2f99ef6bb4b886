//! The protobuf wire format, as far as `onnx.proto` needs it: varints, length-delimited fields
//! and packed repeated scalars. A message is built into a `Vec<u8>` field by field; a nested
//! message is encoded first and then written as a length-delimited field.

const VARINT: u64 = 0;
const LEN: u64 = 2;

/// Appends `v` as a base-128 varint.
pub fn put_varint(buf: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        buf.push((v as u8 & 0x7F) | 0x80);
        v >>= 7;
    }
    buf.push(v as u8);
}

fn put_key(buf: &mut Vec<u8>, field: u32, wire: u64) {
    put_varint(buf, (u64::from(field) << 3) | wire);
}

/// Appends an `int64`/`int32`/enum field (negative values as 10-byte two's complement).
pub fn put_int(buf: &mut Vec<u8>, field: u32, v: i64) {
    put_key(buf, field, VARINT);
    put_varint(buf, v as u64);
}

/// Appends a `bytes`, `string` or nested-message field.
pub fn put_bytes(buf: &mut Vec<u8>, field: u32, bytes: &[u8]) {
    put_key(buf, field, LEN);
    put_varint(buf, bytes.len() as u64);
    buf.extend_from_slice(bytes);
}

/// Appends a `string` field.
pub fn put_str(buf: &mut Vec<u8>, field: u32, s: &str) {
    put_bytes(buf, field, s.as_bytes());
}

/// Appends a packed `repeated int64` field.
pub fn put_packed_ints(buf: &mut Vec<u8>, field: u32, vs: &[i64]) {
    let mut body = Vec::new();
    vs.iter().for_each(|&v| put_varint(&mut body, v as u64));
    put_bytes(buf, field, &body);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn encodings_match_the_protobuf_spec_examples() {
        // From the protobuf encoding guide: 150 in field 1 is `08 96 01`; "testing" in
        // field 2 is `12 07 74 65 73 74 69 6e 67`; packed [3, 270, 86942] in field 4 is
        // `22 06 03 8E 02 9E A7 05`.
        let mut b = Vec::new();
        put_int(&mut b, 1, 150);
        assert_eq!(b, [0x08, 0x96, 0x01]);
        b.clear();
        put_str(&mut b, 2, "testing");
        assert_eq!(b, [0x12, 0x07, 0x74, 0x65, 0x73, 0x74, 0x69, 0x6e, 0x67]);
        b.clear();
        put_packed_ints(&mut b, 4, &[3, 270, 86942]);
        assert_eq!(b, [0x22, 0x06, 0x03, 0x8E, 0x02, 0x9E, 0xA7, 0x05]);
        b.clear();
        put_int(&mut b, 1, -1);
        assert_eq!(b.len(), 11);
    }
}
