//! A study's table as Parquet (pandas, polars and DuckDB read it): the same columns as the CSV,
//! typed — the point index INT64, numbers DOUBLE, the regime, status and text levels UTF-8 —
//! in one row group, written once the table is complete (at the end of a shard, or at a merge).

use std::path::Path;
use std::sync::Arc;

use parquet::basic::{ConvertedType, Repetition, Type as PhysicalType};
use parquet::data_type::{ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::file::writer::SerializedFileWriter;
use parquet::record::Field;
use parquet::schema::types::Type;

use super::rows::{Rows, TableError};

/// Whether a file name asks for Parquet.
pub fn is_parquet(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("parquet"))
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Int,
    Double,
    Text,
}

fn err(path: &Path, e: impl std::fmt::Display) -> TableError {
    TableError(format!("{}: {e}", path.display()))
}

fn kinds(header: &[String], rows: &Rows) -> Vec<Kind> {
    header
        .iter()
        .enumerate()
        .map(|(c, name)| {
            if name == "point" {
                Kind::Int
            } else if rows
                .values()
                .all(|r| r.get(c).is_some_and(|v| v.parse::<f64>().is_ok()))
                && !rows.is_empty()
                && name != "regime"
                && name != "status"
            {
                Kind::Double
            } else {
                Kind::Text
            }
        })
        .collect()
}

/// Writes `rows` under `header` to the Parquet file `path`, atomically.
pub fn write(path: &Path, header: &[String], rows: &Rows) -> Result<(), TableError> {
    let kinds = kinds(header, rows);
    let fields = header
        .iter()
        .zip(&kinds)
        .map(|(name, kind)| {
            let b = match kind {
                Kind::Int => Type::primitive_type_builder(name, PhysicalType::INT64),
                Kind::Double => Type::primitive_type_builder(name, PhysicalType::DOUBLE),
                Kind::Text => Type::primitive_type_builder(name, PhysicalType::BYTE_ARRAY)
                    .with_converted_type(ConvertedType::UTF8),
            };
            b.with_repetition(Repetition::REQUIRED)
                .build()
                .map(Arc::new)
                .map_err(|e| err(path, e))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let schema = Type::group_type_builder("acmlab_study")
        .with_fields(fields)
        .build()
        .map_err(|e| err(path, e))?;
    let file = crate::io::AtomicFile::create(path).map_err(|e| TableError(e.to_string()))?;
    let props = Arc::new(WriterProperties::builder().build());
    let mut writer =
        SerializedFileWriter::new(file, Arc::new(schema), props).map_err(|e| err(path, e))?;
    let mut group = writer.next_row_group().map_err(|e| err(path, e))?;
    let mut c = 0;
    while let Some(mut column) = group.next_column().map_err(|e| err(path, e))? {
        let cells = rows.values().map(|r| r.get(c).map_or("", String::as_str));
        match kinds[c] {
            Kind::Int => {
                let v: Vec<i64> = cells.map(|s| s.parse().unwrap_or(-1)).collect();
                column.typed::<Int64Type>().write_batch(&v, None, None)
            }
            Kind::Double => {
                let v: Vec<f64> = cells.map(|s| s.parse().unwrap_or(f64::NAN)).collect();
                column.typed::<DoubleType>().write_batch(&v, None, None)
            }
            Kind::Text => {
                let v: Vec<ByteArray> = cells.map(ByteArray::from).collect();
                column.typed::<ByteArrayType>().write_batch(&v, None, None)
            }
        }
        .map_err(|e| err(path, e))?;
        column.close().map_err(|e| err(path, e))?;
        c += 1;
    }
    group.close().map_err(|e| err(path, e))?;
    let file = writer.into_inner().map_err(|e| err(path, e))?;
    file.commit().map_err(|e| TableError(e.to_string()))
}

/// Reads a table written by [`write()`] back as text cells (numbers in shortest round-trip form,
/// as the CSV holds them).
pub fn read(path: &Path) -> Result<(Vec<String>, Rows), TableError> {
    let file = std::fs::File::open(path).map_err(|e| err(path, e))?;
    let reader = SerializedFileReader::new(file).map_err(|e| err(path, e))?;
    let header: Vec<String> = reader
        .metadata()
        .file_metadata()
        .schema_descr()
        .columns()
        .iter()
        .map(|c| c.name().to_string())
        .collect();
    let mut rows = Rows::new();
    for row in reader.get_row_iter(None).map_err(|e| err(path, e))? {
        let row = row.map_err(|e| err(path, e))?;
        let cells: Vec<String> = row
            .get_column_iter()
            .map(|(_, f)| match f {
                Field::Long(v) => v.to_string(),
                Field::Double(v) => crate::io::format_number(*v),
                Field::Str(s) => s.clone(),
                other => other.to_string(),
            })
            .collect();
        let index: usize = cells
            .first()
            .and_then(|c| c.parse().ok())
            .ok_or_else(|| err(path, "a row without its point index"))?;
        rows.insert(index, cells);
    }
    Ok((header, rows))
}
