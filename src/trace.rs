//! The trace of a run: named columns of f64 samples, one row per recorded step.

/// Columnar sample buffers. Row `i` is `columns[c][i]` for every column `c`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Trace {
    /// An empty trace with the given column names.
    pub fn new(names: Vec<String>) -> Self {
        let columns = names.iter().map(|_| Vec::new()).collect();
        Self { names, columns }
    }

    /// Reserves room for `rows` more rows in every column.
    pub fn reserve(&mut self, rows: usize) {
        for c in &mut self.columns {
            c.reserve(rows);
        }
    }

    /// Column names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of recorded rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// True when no row was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column at `index`.
    pub fn column(&self, index: usize) -> Option<&[f64]> {
        self.columns.get(index).map(Vec::as_slice)
    }

    /// The column called `name`.
    pub fn column_by_name(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        self.column(i)
    }

    /// Appends one row; `row` holds one value per column, in column order.
    pub fn push_row(&mut self, row: impl IntoIterator<Item = f64>) {
        let mut n = 0;
        for (c, v) in self.columns.iter_mut().zip(row) {
            c.push(v);
            n += 1;
        }
        debug_assert_eq!(n, self.columns.len(), "row length must match the columns");
    }

    /// Writes the trace as CSV with a header line.
    pub fn write_csv<W: std::io::Write>(&self, mut out: W) -> std::io::Result<()> {
        writeln!(out, "{}", self.names.join(","))?;
        let mut line = String::new();
        for i in 0..self.len() {
            line.clear();
            for (j, c) in self.columns.iter().enumerate() {
                if j > 0 {
                    line.push(',');
                }
                line.push_str(&format!("{}", c[i]));
            }
            writeln!(out, "{line}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_and_columns() {
        let mut t = Trace::new(vec!["t".into(), "x".into()]);
        assert!(t.is_empty());
        t.push_row([0.0, 1.0]);
        t.push_row([0.1, 2.0]);
        assert_eq!(t.len(), 2);
        assert_eq!(t.column_by_name("x"), Some(&[1.0, 2.0][..]));
        let mut buf = Vec::new();
        t.write_csv(&mut buf).unwrap();
        assert_eq!(String::from_utf8(buf).unwrap(), "t,x\n0,1\n0.1,2\n");
    }
}
