//! The bytes a page and its workers exchange: little-endian whole numbers, floats as their
//! bits (so NaN, infinities and every last bit arrive as sent), strings and lists with their
//! length first. Hand-written rather than derived: serde's derived code for these messages
//! and serde_json's reader for them cost the page's first download about 12 KB gzipped (its
//! budget is 300 KB), and these few lines do the same exactly.
//!
//! Reading never trusts a length: a list must fit in the bytes left before anything is
//! reserved for it, so a cut or corrupt message is an error, not a huge allocation.

use core::fmt;

/// Bytes that are not a message: cut short, longer than their contents, or holding a value
/// no message holds. One error for all of them (each kind would cost the page's wasm code for
/// a message nobody acts on differently).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct WireError;

impl fmt::Display for WireError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a message between the page and a worker was cut short or garbled")
    }
}

impl core::error::Error for WireError {}

/// A message's bytes as they are written.
#[derive(Debug, Default)]
pub struct Writer {
    bytes: Vec<u8>,
}

impl Writer {
    /// One byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// A yes or no, as one byte.
    pub fn bool(&mut self, v: bool) {
        self.u8(u8::from(v));
    }

    /// Four bytes.
    pub fn u32(&mut self, v: u32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// Eight bytes.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// A count or an index, as eight bytes.
    pub fn usize(&mut self, v: usize) {
        self.u64(v as u64);
    }

    /// A float's bits.
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }

    /// A list's length.
    fn len(&mut self, n: usize) {
        self.u32(u32::try_from(n).unwrap_or(u32::MAX));
    }

    /// A string: its length in bytes, then its UTF-8.
    pub fn str(&mut self, s: &str) {
        self.len(s.len());
        self.bytes.extend_from_slice(s.as_bytes());
    }

    /// Floats: their number, then each one's bits.
    pub fn f64s(&mut self, xs: &[f64]) {
        self.len(xs.len());
        xs.iter().for_each(|&x| self.f64(x));
    }

    /// Whole numbers: their number, then each one.
    pub fn u32s(&mut self, xs: &[u32]) {
        self.len(xs.len());
        xs.iter().for_each(|&x| self.u32(x));
    }

    /// CartPole states: their number, then their four floats each.
    pub fn states(&mut self, states: &[[f64; 4]]) {
        self.len(states.len());
        states.iter().flatten().for_each(|&x| self.f64(x));
    }

    /// Strings: their number, then each one.
    pub fn strs(&mut self, xs: &[String]) {
        self.len(xs.len());
        xs.iter().for_each(|x| self.str(x));
    }

    /// An optional value: a byte saying whether it is there, then the value.
    pub fn option<T>(&mut self, v: Option<&T>, put: impl FnOnce(&mut Writer, &T)) {
        self.bool(v.is_some());
        if let Some(v) = v {
            put(self, v);
        }
    }

    /// A list of values: their number, then each one, for [`Reader::list`].
    pub fn list<T>(&mut self, xs: &[T], mut put: impl FnMut(&mut Writer, &T)) {
        self.len(xs.len());
        xs.iter().for_each(|x| put(self, x));
    }

    /// The bytes written.
    pub fn finish(self) -> Vec<u8> {
        self.bytes
    }
}

/// A message's bytes as they are read.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader of `bytes` from the first.
    pub fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes }
    }

    /// The next `n` bytes.
    fn bytes(&mut self, n: usize) -> Result<&'a [u8], WireError> {
        let (head, rest) = self.bytes.split_at_checked(n).ok_or(WireError)?;
        self.bytes = rest;
        Ok(head)
    }

    /// The next eight bytes as a number.
    fn word(&mut self) -> Result<u64, WireError> {
        Ok(le(self.bytes(8)?))
    }

    /// One byte.
    pub fn u8(&mut self) -> Result<u8, WireError> {
        Ok(self.bytes(1)?[0])
    }

    /// A yes or no.
    pub fn bool(&mut self) -> Result<bool, WireError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(WireError),
        }
    }

    /// Four bytes.
    pub fn u32(&mut self) -> Result<u32, WireError> {
        Ok(le(self.bytes(4)?) as u32)
    }

    /// Eight bytes.
    pub fn u64(&mut self) -> Result<u64, WireError> {
        self.word()
    }

    /// A count or an index; one too large for this machine is an error.
    pub fn usize(&mut self) -> Result<usize, WireError> {
        usize::try_from(self.word()?).map_err(|_| WireError)
    }

    /// A float from its bits.
    pub fn f64(&mut self) -> Result<f64, WireError> {
        self.word().map(f64::from_bits)
    }

    /// A list's length, checked against the bytes left for items of `item_bytes` each.
    fn len(&mut self, item_bytes: usize) -> Result<usize, WireError> {
        let n = self.u32()? as usize;
        if n.saturating_mul(item_bytes.max(1)) > self.bytes.len() {
            return Err(WireError);
        }
        Ok(n)
    }

    /// A string.
    pub fn string(&mut self) -> Result<String, WireError> {
        let n = self.len(1)?;
        let text = self.bytes(n)?;
        String::from_utf8(text.to_vec()).map_err(|_| WireError)
    }

    /// Floats. (Whole lists are read without a check per item: less of the page's wasm.)
    pub fn f64s(&mut self) -> Result<Vec<f64>, WireError> {
        let n = self.len(8)?;
        let words = self.bytes(n * 8)?.chunks_exact(8);
        Ok(words.map(|w| f64::from_bits(le(w))).collect())
    }

    /// Whole numbers.
    pub fn u32s(&mut self) -> Result<Vec<u32>, WireError> {
        let n = self.len(4)?;
        Ok(self
            .bytes(n * 4)?
            .chunks_exact(4)
            .map(|w| le(w) as u32)
            .collect())
    }

    /// CartPole states.
    pub fn states(&mut self) -> Result<Vec<[f64; 4]>, WireError> {
        let n = self.len(32)?;
        let states = self.bytes(n * 32)?.chunks_exact(32);
        Ok(states
            .map(|s| [0, 8, 16, 24].map(|i| f64::from_bits(le(&s[i..i + 8]))))
            .collect())
    }

    /// Strings.
    pub fn strings(&mut self) -> Result<Vec<String>, WireError> {
        self.list(4, Reader::string)
    }

    /// An optional value.
    pub fn option<T>(
        &mut self,
        take: impl FnOnce(&mut Reader<'a>) -> Result<T, WireError>,
    ) -> Result<Option<T>, WireError> {
        if self.bool()? {
            take(self).map(Some)
        } else {
            Ok(None)
        }
    }

    /// A list of values of at least `item_bytes` each.
    pub fn list<T>(
        &mut self,
        item_bytes: usize,
        mut take: impl FnMut(&mut Reader<'a>) -> Result<T, WireError>,
    ) -> Result<Vec<T>, WireError> {
        let n = self.len(item_bytes)?;
        // A loop rather than collecting `Result`s: less code in the page's wasm.
        let mut out = Vec::with_capacity(n);
        for _ in 0..n {
            out.push(take(self)?);
        }
        Ok(out)
    }

    /// Nothing may be left over.
    pub fn end(&self) -> Result<(), WireError> {
        if self.bytes.is_empty() {
            Ok(())
        } else {
            Err(WireError)
        }
    }
}

/// A little-endian whole number from up to eight bytes.
fn le(bytes: &[u8]) -> u64 {
    bytes.iter().rev().fold(0, |n, &b| n << 8 | u64::from(b))
}

/// A value that goes between the page and a worker as bytes.
pub trait Wire: Sized {
    /// Writes the value.
    fn put(&self, w: &mut Writer);

    /// Reads a value [`put`](Wire::put) wrote.
    fn take(r: &mut Reader<'_>) -> Result<Self, WireError>;

    /// The value's bytes.
    fn to_bytes(&self) -> Vec<u8> {
        let mut w = Writer::default();
        self.put(&mut w);
        w.finish()
    }

    /// The value in `bytes`, which must hold it and nothing more.
    fn from_bytes(bytes: &[u8]) -> Result<Self, WireError> {
        let mut r = Reader::new(bytes);
        let v = Self::take(&mut r)?;
        r.end()?;
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_come_back_bit_for_bit_and_every_kind_round_trips() {
        let awkward = [
            f64::NAN,
            f64::INFINITY,
            -0.0,
            0.1 + 0.2,
            1.0 / 3.0,
            f64::MIN_POSITIVE / 3.0,
        ];
        let mut w = Writer::default();
        w.f64s(&awkward);
        w.u32s(&[0, u32::MAX]);
        w.states(&[[awkward[0], 1.0, 2.0, awkward[3]]]);
        w.strs(&["Solved after 74 trials ✔".into(), String::new()]);
        w.option(Some(&7u64), |w, v| w.u64(*v));
        w.option(None::<&u64>, |w, v| w.u64(*v));
        w.usize(usize::MAX);
        let bytes = w.finish();
        let mut r = Reader::new(&bytes);
        let bits = |xs: &[f64]| xs.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&r.f64s().unwrap()), bits(&awkward));
        assert_eq!(r.u32s().unwrap(), [0, u32::MAX]);
        assert_eq!(
            bits(r.states().unwrap().as_flattened()),
            bits(&[awkward[0], 1.0, 2.0, awkward[3]])
        );
        assert_eq!(r.strings().unwrap(), ["Solved after 74 trials ✔", ""]);
        assert_eq!(r.option(|r| r.u64()).unwrap(), Some(7));
        assert_eq!(r.option(|r| r.u64()).unwrap(), None);
        assert_eq!(r.usize().unwrap(), usize::MAX);
        assert!(r.end().is_ok());
    }

    #[test]
    fn a_huge_length_or_a_cut_message_is_an_error_before_any_allocation() {
        let mut w = Writer::default();
        w.u32(u32::MAX); // "four billion floats follow"
        w.f64(1.0);
        assert_eq!(Reader::new(&w.finish()).f64s(), Err(WireError));
        let mut w = Writer::default();
        w.str("hello");
        let bytes = w.finish();
        assert_eq!(Reader::new(&bytes[..6]).string(), Err(WireError));
        assert!(Reader::new(&[2]).bool().is_err());
        assert!(Reader::new(&[0, 0]).end().is_err());
        let mut w = Writer::default();
        w.u32(2);
        w.u8(0xff);
        w.u8(0xfe);
        assert_eq!(Reader::new(&w.finish()).string(), Err(WireError));
    }
}
