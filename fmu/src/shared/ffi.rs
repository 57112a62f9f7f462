//! C arrays as slices, for the exports of both interfaces.

/// A C array as a slice: empty when n is 0, None when NULL or absurdly long.
///
/// # Safety
/// A non-NULL `p` points to `n` valid values that outlive `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts(p, n))
}

/// A mutable C array as a slice, as [`slice`].
///
/// # Safety
/// A non-NULL `p` points to `n` writable values that outlive `'a`, aliased by nothing else.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() || n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return None;
    }
    Some(std::slice::from_raw_parts_mut(p, n))
}
