//! Moving numbers between Python buffers (NumPy arrays) and Rust slices. The Python side
//! allocates the arrays; the native layer only fills or reads them, so no NumPy C API is needed.

use pyo3::buffer::{Element, PyBuffer};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The contents of a C-contiguous buffer of `T` (any length; the env checks it).
pub fn read<T: Element + Default>(obj: &Bound<'_, PyAny>) -> PyResult<Vec<T>> {
    let buf = PyBuffer::<T>::get(obj)?;
    let mut out = vec![T::default(); buf.item_count()];
    buf.copy_to_slice(obj.py(), &mut out)?;
    Ok(out)
}

/// Copy `src` into the writable C-contiguous buffer `obj` (named `what` in errors).
pub fn write<T: Element>(obj: &Bound<'_, PyAny>, src: &[T], what: &str) -> PyResult<()> {
    let buf = PyBuffer::<T>::get(obj)?;
    if buf.item_count() != src.len() {
        return Err(PyValueError::new_err(format!(
            "{what} buffer holds {} values, expected {}",
            buf.item_count(),
            src.len()
        )));
    }
    buf.copy_from_slice(obj.py(), src)
}
