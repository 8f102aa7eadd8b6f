//! The in-memory form of a study's table, shared by its CSV and Parquet files.

use std::collections::BTreeMap;

/// A study table could not be read or written.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct TableError(pub String);

/// A table's rows by point index, each row its cells.
pub type Rows = BTreeMap<usize, Vec<String>>;
