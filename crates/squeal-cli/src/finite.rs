//! No NaN or infinity reaches a result file.
//!
//! serde_json writes a non-finite float as `null`, silently: a reader then sees a missing
//! value where the program produced nonsense. [`check_json`] walks any `Serialize` value
//! before it is written and names the first non-finite number by its JSON path (through
//! `serde_path_to_error`, which wraps this walker and tracks the path); [`check_csv`] does the
//! same for CSV text by row and column name.

use serde::Serialize;
use serde::ser;
use std::fmt;

/// The first non-finite number of `value`, named by its JSON path (`unstable[3].re_lambda`).
pub fn check_json<T: Serialize + ?Sized>(value: &T) -> Result<(), String> {
    serde_path_to_error::serialize(value, FiniteWalker).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." {
            inner.0
        } else {
            format!("{path}: {}", inner.0)
        }
    })
}

/// The first cell of a CSV text (header line first, comma-separated, no quoted commas) that
/// holds a non-finite number as Rust formats it (`NaN`, `inf`, `-inf`).
pub fn check_csv(text: &str) -> Result<(), String> {
    let (header, rows) = text.split_once('\n').unwrap_or((text, ""));
    let header: Vec<&str> = header.trim_end_matches('\r').split(',').collect();
    check_csv_rows(&header, rows, 0)
}

/// [`check_csv`] of rows without their header (whose column names are `header`), the first
/// of them row `first_row` (0-based) of the file: one piece of a CSV file written in pieces.
///
/// Every cell it refuses holds an `N` or an `i`, so text with neither byte is passed
/// without splitting it into cells: a time history's 30 MB of finite numbers (digits, `.`,
/// `-`, `e`) are one scan in 64-byte blocks the compiler vectorises.
pub fn check_csv_rows(header: &[&str], rows: &str, first_row: usize) -> Result<(), String> {
    let marked = |block: &[u8]| {
        block.iter().fold(0u8, |seen, &b| {
            seen | u8::from(b == b'N') | u8::from(b == b'i')
        }) != 0
    };
    let blocks = rows.as_bytes().chunks_exact(64);
    let rest = blocks.remainder();
    let may_hold_non_finite = blocks.into_iter().any(marked) || marked(rest);
    if may_hold_non_finite {
        check_cells(header, rows, first_row)
    } else {
        Ok(())
    }
}

/// [`check_csv_rows`] cell by cell.
fn check_cells(header: &[&str], rows: &str, first_row: usize) -> Result<(), String> {
    for (row, line) in rows.lines().enumerate() {
        let row = first_row + row;
        for (col, cell) in line.split(',').enumerate() {
            let cell = cell.trim();
            if matches!(cell, "NaN" | "-NaN" | "inf" | "-inf" | "+inf") {
                let name = header.get(col).copied().unwrap_or("?");
                return Err(format!(
                    "row {} (line {}), column {name}: {cell} is not a finite number",
                    row + 1,
                    row + 2
                ));
            }
        }
    }
    Ok(())
}

/// The walker's error: the message, without the path (added by `check_json`).
#[derive(Debug)]
pub struct NotFinite(String);

impl fmt::Display for NotFinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NotFinite {}

impl ser::Error for NotFinite {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        NotFinite(msg.to_string())
    }
}

/// A serializer that produces nothing and fails at the first non-finite float.
struct FiniteWalker;

fn float(v: f64) -> Result<(), NotFinite> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(NotFinite(format!(
            "{v} is not a finite number (results never hold NaN or infinity)"
        )))
    }
}

macro_rules! accept {
    ($($name:ident: $ty:ty),* $(,)?) => {
        $(fn $name(self, _: $ty) -> Result<(), NotFinite> { Ok(()) })*
    };
}

impl ser::Serializer for FiniteWalker {
    type Ok = ();
    type Error = NotFinite;
    type SerializeSeq = Self;
    type SerializeTuple = Self;
    type SerializeTupleStruct = Self;
    type SerializeTupleVariant = Self;
    type SerializeMap = Self;
    type SerializeStruct = Self;
    type SerializeStructVariant = Self;

    accept!(serialize_bool: bool, serialize_i8: i8, serialize_i16: i16, serialize_i32: i32,
        serialize_i64: i64, serialize_u8: u8, serialize_u16: u16, serialize_u32: u32,
        serialize_u64: u64, serialize_char: char, serialize_str: &str, serialize_bytes: &[u8],
        serialize_unit_struct: &'static str);

    fn serialize_f32(self, v: f32) -> Result<(), NotFinite> {
        float(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), NotFinite> {
        float(v)
    }
    fn serialize_none(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_unit_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
    ) -> Result<(), NotFinite> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        value: &T,
    ) -> Result<(), NotFinite> {
        value.serialize(self)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_tuple(self, _: usize) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self, NotFinite> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self, NotFinite> {
        Ok(self)
    }
}

// The compound parts of a value walk their elements with the same walker; serde's traits
// differ only in their names and in whether a field name comes along.
macro_rules! walk_elements {
    ($($part:ident::$method:ident),*) => {$(
        impl ser::$part for FiniteWalker {
            type Ok = ();
            type Error = NotFinite;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), NotFinite> {
                v.serialize(FiniteWalker)
            }
            fn end(self) -> Result<(), NotFinite> {
                Ok(())
            }
        }
    )*};
}

macro_rules! walk_named_fields {
    ($($part:ident),*) => {$(
        impl ser::$part for FiniteWalker {
            type Ok = ();
            type Error = NotFinite;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                _: &'static str,
                v: &T,
            ) -> Result<(), NotFinite> {
                v.serialize(FiniteWalker)
            }
            fn end(self) -> Result<(), NotFinite> {
                Ok(())
            }
        }
    )*};
}

walk_elements!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);
walk_named_fields!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for FiniteWalker {
    type Ok = ();
    type Error = NotFinite;
    /// The key is walked too: `serde_path_to_error` captures it for the path only when the
    /// wrapped serializer serializes it (a flattened struct's fields are map entries).
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), NotFinite> {
        k.serialize(FiniteWalker)
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), NotFinite> {
        v.serialize(FiniteWalker)
    }
    fn end(self) -> Result<(), NotFinite> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    #[derive(Serialize)]
    struct Entry {
        case: usize,
        re_lambda: f64,
    }

    #[derive(Serialize)]
    struct Summary {
        seed: u64,
        unstable: Vec<Entry>,
        range: Option<[f64; 3]>,
    }

    #[test]
    fn finite_values_pass() {
        let s = Summary {
            seed: 1,
            unstable: vec![Entry {
                case: 0,
                re_lambda: 1.2,
            }],
            range: Some([1.0, 2.0, 3.0]),
        };
        assert_eq!(check_json(&s), Ok(()));
    }

    #[test]
    fn a_nan_is_named_by_its_path() {
        let s = Summary {
            seed: 1,
            unstable: vec![
                Entry {
                    case: 0,
                    re_lambda: 1.2,
                },
                Entry {
                    case: 4,
                    re_lambda: f64::NAN,
                },
            ],
            range: None,
        };
        let e = check_json(&s).unwrap_err();
        assert!(e.starts_with("unstable[1].re_lambda: NaN"), "{e}");
        let s = Summary {
            seed: 1,
            unstable: vec![],
            range: Some([1.0, f64::INFINITY, 3.0]),
        };
        let e = check_json(&s).unwrap_err();
        // Fixed-size arrays are tuples to serde: the path names the field, not the element.
        assert!(e.starts_with("range: inf"), "{e}");
    }

    #[test]
    fn json_values_are_walked_too() {
        let v = serde_json::json!({ "a": [1.0, 2.0], "b": { "c": "text" } });
        assert_eq!(check_json(&v), Ok(()));
    }

    #[test]
    fn csv_cells_are_checked_by_column() {
        assert_eq!(check_csv("a,b\n1,2\n3,4\n"), Ok(()));
        let e = check_csv("case,re_lambda\n0,1.5\n1,NaN\n").unwrap_err();
        assert!(
            e.contains("row 2") && e.contains("re_lambda") && e.contains("NaN"),
            "{e}"
        );
        let e = check_csv("f,x\n1,-inf\n").unwrap_err();
        assert!(e.contains("column x: -inf"), "{e}");
        // Text that merely contains the letters is not a number.
        assert_eq!(check_csv("name\ninflow\nNaNa\n"), Ok(()));
    }

    #[test]
    fn the_byte_scan_refuses_what_the_cells_refuse() {
        // Rows of numbers with a non-finite cell at every position of a 256-byte block and
        // across blocks, and rows with only the letters: the scan and the cell-by-cell check
        // give the same answer (the same message).
        let header = ["a", "b", "c"];
        let row = "1.25e-3,-4e2,7.5e0\n";
        for bad in ["NaN", "-NaN", "inf", "-inf", "+inf", "info", "Nx"] {
            for at in 0..40 {
                let mut rows = row.repeat(at);
                rows.push_str(&format!("1e0,{bad},2e0\n"));
                rows.push_str(&row.repeat(3));
                assert_eq!(
                    check_csv_rows(&header, &rows, 5),
                    check_cells(&header, &rows, 5),
                    "{bad} after {at} rows"
                );
            }
        }
        let e = check_csv_rows(&header, &format!("{}inf,1e0,2e0\n", row.repeat(30)), 0);
        assert!(e.unwrap_err().contains("row 31 (line 32), column a: inf"));
        assert_eq!(check_csv_rows(&header, &row.repeat(1000), 0), Ok(()));
    }
}
