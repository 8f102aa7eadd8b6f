//! Named time series recorded during a run (one row per output interval).

use crate::io::Table;

/// Columns of numbers with names carrying their units; rows appended as the run goes.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recorder {
    table: Table,
}

impl Recorder {
    /// An empty recorder with these columns.
    pub fn new(columns: Vec<String>) -> Self {
        Self {
            table: Table {
                columns,
                rows: Vec::new(),
            },
        }
    }

    /// Appends one row (as long as the columns).
    pub fn push(&mut self, row: Vec<f64>) {
        debug_assert_eq!(row.len(), self.table.columns.len());
        self.table.rows.push(row);
    }

    /// Column names.
    pub fn columns(&self) -> &[String] {
        &self.table.columns
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.table.rows.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.table.rows.is_empty()
    }

    /// A column by name.
    pub fn series(&self, name: &str) -> Option<Vec<f64>> {
        self.table.column(name)
    }

    /// The whole record as a table.
    pub fn table(&self) -> &Table {
        &self.table
    }

    /// Takes the record out.
    pub fn into_table(self) -> Table {
        self.table
    }
}
