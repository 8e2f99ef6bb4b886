//! CRC-32C (Castagnoli), the checksum of TensorFlow's record framing.
//!
//! Reflected polynomial `0x82F63B78`, initial value and final xor `0xFFFF_FFFF`; table-driven, one byte at
//! a time (fast enough for a few scalars per step). TensorFlow stores *masked* checksums,
//! `((crc >> 15) | (crc << 17)) + 0xa282ead8` (wrapping), so that a CRC of data that itself holds CRCs does
//! not degenerate.

/// Reflected CRC-32C polynomial.
const POLY: u32 = 0x82F6_3B78;

/// The delta TensorFlow adds when masking a CRC.
const MASK_DELTA: u32 = 0xA282_EAD8;

/// Lookup table: the CRC register after shifting out one byte value.
const TABLE: [u32; 256] = build_table();

const fn build_table() -> [u32; 256] {
    let mut table = [0u32; 256];
    let mut i = 0;
    while i < 256 {
        let mut crc = i as u32;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 1 != 0 { (crc >> 1) ^ POLY } else { crc >> 1 };
            bit += 1;
        }
        table[i] = crc;
        i += 1;
    }
    table
}

/// CRC-32C of `data`.
pub fn crc32c(data: &[u8]) -> u32 {
    let mut crc = !0u32;
    for &byte in data {
        crc = TABLE[((crc ^ byte as u32) & 0xFF) as usize] ^ (crc >> 8);
    }
    !crc
}

/// TensorFlow's masked form of a CRC: `((crc >> 15) | (crc << 17)) + 0xa282ead8`.
pub fn mask(crc: u32) -> u32 {
    crc.rotate_right(15).wrapping_add(MASK_DELTA)
}

/// Inverse of [`mask`].
pub fn unmask(masked: u32) -> u32 {
    masked.wrapping_sub(MASK_DELTA).rotate_left(15)
}

/// Masked CRC-32C of `data`, as stored in a TensorFlow record.
pub fn masked_crc32c(data: &[u8]) -> u32 {
    mask(crc32c(data))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_value_of_the_standard_string() {
        // The "check" value of CRC-32C in every CRC catalogue.
        assert_eq!(crc32c(b"123456789"), 0xE306_9283);
    }

    #[test]
    fn rfc3720_vectors() {
        // iSCSI (RFC 3720, B.4) test patterns.
        assert_eq!(crc32c(&[0u8; 32]), 0x8A91_36AA);
        assert_eq!(crc32c(&[0xFFu8; 32]), 0x62A8_AB43);
        let ascending: Vec<u8> = (0u8..32).collect();
        assert_eq!(crc32c(&ascending), 0x46DD_794E);
        let descending: Vec<u8> = (0u8..32).rev().collect();
        assert_eq!(crc32c(&descending), 0x113F_DB5C);
    }

    #[test]
    fn empty_input() {
        assert_eq!(crc32c(b""), 0);
    }

    #[test]
    #[allow(clippy::manual_rotate)] // spelled out as TensorFlow's `crc32c.h` writes it
    fn mask_matches_the_formula_and_inverts() {
        for crc in [0u32, 1, 0xE306_9283, 0xFFFF_FFFF, 0x8000_0000] {
            let expected = ((crc >> 15) | (crc << 17)).wrapping_add(0xa282_ead8);
            assert_eq!(mask(crc), expected);
            assert_eq!(unmask(mask(crc)), crc);
        }
    }

    #[test]
    fn masked_values_from_tensorboard() {
        // From tensorboard 2.22 (pip):
        //   from tensorboard.compat.tensorflow_stub.pywrap_tensorflow import masked_crc32c
        //   hex(masked_crc32c(b"123456789")), hex(masked_crc32c(b"\0" * 8)),
        //   hex(masked_crc32c(struct.pack("<Q", 24)))
        assert_eq!(masked_crc32c(b"123456789"), 0xC78A_B0E5);
        assert_eq!(masked_crc32c(&[0u8; 8]), 0x0798_0329);
        assert_eq!(masked_crc32c(&24u64.to_le_bytes()), 0x224B_7FA3);
    }
}
