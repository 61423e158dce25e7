//! What a run computes from its configuration's plant, sets, approximator, law and bounds
//! alone (the best fit's worst case, `theta*`), kept for the last few configurations by that
//! key (`TrackingModel::fit_key`): a tuning, a sweep or a slider that changes only gains
//! computes each once.

use std::sync::Mutex;

/// The values of the last `size` keys, the oldest dropped first. An empty key is never kept.
pub(crate) struct Kept<T> {
    entries: Mutex<Vec<(String, T)>>,
    size: usize,
}

impl<T: Clone> Kept<T> {
    /// An empty store of `size` keys.
    pub(crate) const fn new(size: usize) -> Self {
        Self {
            entries: Mutex::new(Vec::new()),
            size,
        }
    }

    /// The value kept for `key`.
    pub(crate) fn get(&self, key: &str) -> Option<T> {
        if key.is_empty() {
            return None;
        }
        let entries = self.entries.lock().ok()?;
        entries
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.clone())
    }

    /// Keeps `value` for `key`.
    pub(crate) fn keep(&self, key: &str, value: T) {
        if key.is_empty() {
            return;
        }
        if let Ok(mut entries) = self.entries.lock() {
            if entries.len() >= self.size {
                entries.remove(0);
            }
            entries.push((key.to_string(), value));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_keys_are_kept_and_the_oldest_goes_first() {
        let kept = Kept::new(2);
        kept.keep("a", 1);
        kept.keep("b", 2);
        kept.keep("", 9);
        assert_eq!(
            (kept.get("a"), kept.get("b"), kept.get("")),
            (Some(1), Some(2), None)
        );
        kept.keep("c", 3);
        assert_eq!(
            (kept.get("a"), kept.get("b"), kept.get("c")),
            (None, Some(2), Some(3))
        );
    }
}
