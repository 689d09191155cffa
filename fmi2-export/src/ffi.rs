//! The C-side helpers both standards' glue share: statuses (fmi2Status and fmi3Status are the same
//! C enum values, 0 OK to 4 Fatal), strings, slices from pointer arguments, panic messages.

use std::ffi::{CStr, CString, c_char, c_uint};

use crate::instance::Refusal;

/// fmi2Status / fmi3Status: both are a C `unsigned int` with the same values.
pub(crate) type Status = c_uint;
pub(crate) const OK: Status = 0;
pub(crate) const WARNING: Status = 1;
pub(crate) const DISCARD: Status = 2;
pub(crate) const ERROR: Status = 3;
pub(crate) const FATAL: Status = 4;

/// A C string of `text` (NUL bytes become spaces).
pub(crate) fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', " ")).expect("NUL bytes were replaced")
}

/// What a panic said.
pub(crate) fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "a panic without a message".into()
    }
}

/// A read-only slice from a C array; NULL is fine when `n` is 0.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` points to `n` readable elements.
pub(crate) unsafe fn input_slice<'a, T>(
    ptr: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], Refusal> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL for {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid for n elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A writable slice from a C array; NULL is fine when `n` is 0.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` points to `n` writable elements.
pub(crate) unsafe fn output_slice<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], Refusal> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL for {n} elements")));
    }
    // SAFETY: non-NULL and, by the caller's contract, valid and writable for n elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A Rust string from a C string argument (fmi2String and fmi3String are both `const char*`).
///
/// # Safety
/// `ptr` is NULL or a NUL-terminated string.
pub(crate) unsafe fn text(ptr: *const c_char, what: &str) -> Result<String, Refusal> {
    if ptr.is_null() {
        return Err(Refusal::error(format!("{what} is NULL")));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let c = unsafe { CStr::from_ptr(ptr) };
    c.to_str()
        .map(str::to_owned)
        .map_err(|_| Refusal::error(format!("{what} is not UTF-8")))
}

/// Strings from a C array of `n` C strings (categories, String values).
///
/// # Safety
/// `ptr` NULL or valid for `n` elements, each NULL or NUL-terminated.
pub(crate) unsafe fn texts(
    ptr: *const *const c_char,
    n: usize,
    what: &str,
    each: &str,
) -> Result<Vec<String>, Refusal> {
    // SAFETY: forwarded contract.
    unsafe { input_slice(ptr, n, what) }?
        .iter()
        // SAFETY: each element NULL or NUL-terminated by the contract.
        .map(|&p| unsafe { text(p, each) })
        .collect()
}
