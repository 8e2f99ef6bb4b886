//! The few pieces of the protobuf wire format that TensorBoard's `Event` messages need, hand-written.
//!
//! A message is a sequence of fields, each a key `(field_number << 3) | wire_type` as a varint followed by
//! the value: wire type 0 = varint (int64), 1 = 8 bytes LE (double), 2 = varint length + bytes (string,
//! sub-message), 5 = 4 bytes LE (float). Groups (3, 4) are obsolete and rejected.

const VARINT: u8 = 0;
const FIXED64: u8 = 1;
const LEN: u8 = 2;
const FIXED32: u8 = 5;

/// Appends `v` as a base-128 varint.
fn put_varint(buf: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        buf.push((v as u8 & 0x7F) | 0x80);
        v >>= 7;
    }
    buf.push(v as u8);
}

fn put_key(buf: &mut Vec<u8>, field: u32, wire: u8) {
    put_varint(buf, (u64::from(field) << 3) | u64::from(wire));
}

/// Appends a `double` field.
pub(crate) fn put_double(buf: &mut Vec<u8>, field: u32, v: f64) {
    put_key(buf, field, FIXED64);
    buf.extend_from_slice(&v.to_le_bytes());
}

/// Appends a `float` field.
pub(crate) fn put_float(buf: &mut Vec<u8>, field: u32, v: f32) {
    put_key(buf, field, FIXED32);
    buf.extend_from_slice(&v.to_le_bytes());
}

/// Appends an `int64` field (two's complement as a 10-byte varint when negative, as protobuf does).
pub(crate) fn put_int64(buf: &mut Vec<u8>, field: u32, v: i64) {
    put_key(buf, field, VARINT);
    put_varint(buf, v as u64);
}

/// Appends a length-delimited field (`string`, `bytes` or an encoded sub-message).
pub(crate) fn put_bytes(buf: &mut Vec<u8>, field: u32, data: &[u8]) {
    put_key(buf, field, LEN);
    put_varint(buf, data.len() as u64);
    buf.extend_from_slice(data);
}

/// The value of one decoded field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum FieldValue<'a> {
    /// Wire type 0.
    Varint(u64),
    /// Wire type 1.
    Fixed64(u64),
    /// Wire type 2.
    Bytes(&'a [u8]),
    /// Wire type 5.
    Fixed32(u32),
}

/// Iterates over the fields of one encoded message.
pub(crate) struct FieldReader<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> FieldReader<'a> {
    /// A reader over the encoded message `data`.
    pub(crate) fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.pos.checked_add(n).filter(|&end| end <= self.data.len());
        let end = end.ok_or_else(|| format!("field runs past the end of the message ({n} bytes wanted)"))?;
        let out = &self.data[self.pos..end];
        self.pos = end;
        Ok(out)
    }

    fn varint(&mut self) -> Result<u64, String> {
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let byte = *self.take(1)?.first().ok_or("empty varint")?;
            v |= u64::from(byte & 0x7F) << shift;
            if byte & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err("varint longer than 10 bytes".to_string())
    }

    /// The next field as `(field_number, value)`, `None` at the end of the message.
    pub(crate) fn next_field(&mut self) -> Result<Option<(u32, FieldValue<'a>)>, String> {
        if self.pos >= self.data.len() {
            return Ok(None);
        }
        let key = self.varint()?;
        let field = u32::try_from(key >> 3).map_err(|_| format!("field number {} too large", key >> 3))?;
        let value = match (key & 7) as u8 {
            VARINT => FieldValue::Varint(self.varint()?),
            FIXED64 => FieldValue::Fixed64(u64::from_le_bytes(array(self.take(8)?)?)),
            LEN => {
                let len = usize::try_from(self.varint()?).map_err(|_| "length does not fit in memory")?;
                FieldValue::Bytes(self.take(len)?)
            }
            FIXED32 => FieldValue::Fixed32(u32::from_le_bytes(array(self.take(4)?)?)),
            wire => return Err(format!("unsupported wire type {wire} for field {field}")),
        };
        Ok(Some((field, value)))
    }
}

fn array<const N: usize>(bytes: &[u8]) -> Result<[u8; N], String> {
    bytes.try_into().map_err(|_| format!("expected {N} bytes"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn varint_encoding_matches_the_protobuf_docs() {
        // "150" is encoded as 96 01 (protobuf encoding guide).
        let mut buf = Vec::new();
        put_int64(&mut buf, 1, 150);
        assert_eq!(buf, [0x08, 0x96, 0x01]);
    }

    #[test]
    fn negative_int64_takes_ten_bytes_and_decodes_back() {
        let mut buf = Vec::new();
        put_int64(&mut buf, 2, -1);
        assert_eq!(buf.len(), 11);
        let mut reader = FieldReader::new(&buf);
        assert_eq!(reader.next_field(), Ok(Some((2, FieldValue::Varint(u64::MAX)))));
        assert_eq!(reader.next_field(), Ok(None));
    }

    #[test]
    fn every_field_kind_round_trips() {
        let mut buf = Vec::new();
        put_double(&mut buf, 1, 1.5);
        put_float(&mut buf, 2, -0.25);
        put_bytes(&mut buf, 3, b"abc");
        put_int64(&mut buf, 200, 1 << 40);
        let mut reader = FieldReader::new(&buf);
        assert_eq!(reader.next_field(), Ok(Some((1, FieldValue::Fixed64(1.5f64.to_bits())))));
        assert_eq!(reader.next_field(), Ok(Some((2, FieldValue::Fixed32((-0.25f32).to_bits())))));
        assert_eq!(reader.next_field(), Ok(Some((3, FieldValue::Bytes(b"abc")))));
        assert_eq!(reader.next_field(), Ok(Some((200, FieldValue::Varint(1 << 40)))));
        assert_eq!(reader.next_field(), Ok(None));
    }

    #[test]
    fn truncated_message_is_an_error_not_a_panic() {
        let mut buf = Vec::new();
        put_bytes(&mut buf, 1, b"hello");
        for cut in 1..buf.len() {
            let mut reader = FieldReader::new(&buf[..cut]);
            assert!(reader.next_field().is_err(), "cut at {cut}");
        }
    }
}
