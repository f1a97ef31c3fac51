//! Reading the fuzzer's bytes as numbers, shared by the targets that build
//! arrays and configurations from them.

/// The next four bytes at `k` as an f32 (zeros past the end), `k` moved on.
pub fn f32_at(data: &[u8], k: &mut usize) -> f32 {
    let mut b = [0u8; 4];
    for x in &mut b {
        *x = data.get(*k).copied().unwrap_or(0);
        *k += 1;
    }
    f32::from_le_bytes(b)
}
