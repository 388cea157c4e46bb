//! The memory budget: what a run may allocate for the things that grow with the input.
//!
//! Three things grow with what a scene asks for, and each is counted against one cap
//! (`--max-memory`): the interpreter's live strings, the flattened scene's tables
//! (instances, bounds, materials, patterns, and the acceleration structure they will
//! need) and the image buffers. What cannot fit is refused with an error before it is
//! allocated, instead of ending in an allocation failure. Everything else a run holds
//! (the syntax tree of one item, the scene graph of one top-level object) is bounded by
//! the file size and the language's own limits.
//!
//! The worst-case bytes per unit are constants here, measured from the types that hold
//! them; tests check them against `size_of` where a type is involved.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

/// Bytes per pixel while rendering, at the peak: the tiles as rendered and the image
/// they are copied into (12 + 12), with adaptive anti-aliasing the first pass's image
/// and its marks (13) as well, and the 8-bit encoding written out (3).
pub const BYTES_PER_PIXEL: u64 = 40;

/// Bytes per bounded object, from flattening to tracing: its instance (64) and box (32)
/// in the scene, then the acceleration structure's build records (32), nodes (32 per
/// object at most), leaf order (4) and the reordered copy of the instances (64), plus
/// room for the tables' growth.
pub const BYTES_PER_OBJECT: u64 = 320;

/// A default for the budget when the machine's memory cannot be read.
const FALLBACK_LIMIT: u64 = 8 << 30;

/// Address space a run needs beyond the budget: the loading thread's stack (1 GiB,
/// reserved, mostly never touched), render thread stacks, the program itself.
const ADDRESS_SPACE_RESERVE: u64 = 3 << 29;

/// A share of the memory budget that is already taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Account {
    /// Strings the interpreter holds.
    Strings,
    /// The flattened scene's tables, or the text of `dump --scene`.
    Tables,
}

/// Why an allocation was refused: what it was for, how much would be in use, and the cap.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OverBudget {
    pub needed: u64,
    pub limit: u64,
}

impl OverBudget {
    /// "1.5 GiB, more than the memory budget of 1.0 GiB", for a message.
    pub fn describe(&self) -> String {
        format!("about {}, more than the memory budget of {}", size_text(self.needed), size_text(self.limit))
    }
}

/// The budget of one run, shared by the interpreter and the scene builder.
#[derive(Clone, Debug)]
pub struct Memory {
    shared: Arc<Shared>,
}

#[derive(Debug)]
struct Shared {
    limit: u64,
    strings: AtomicU64,
    tables: AtomicU64,
}

impl Memory {
    pub fn new(limit: u64) -> Memory {
        Memory { shared: Arc::new(Shared { limit, strings: AtomicU64::new(0), tables: AtomicU64::new(0) }) }
    }

    /// A budget that never refuses, for tools and tests.
    pub fn unlimited() -> Memory {
        Memory::new(u64::MAX)
    }

    pub fn limit(&self) -> u64 {
        self.shared.limit
    }

    fn account(&self, account: Account) -> &AtomicU64 {
        match account {
            Account::Strings => &self.shared.strings,
            Account::Tables => &self.shared.tables,
        }
    }

    /// What the tables take.
    pub fn tables(&self) -> u64 {
        self.shared.tables.load(Ordering::Relaxed)
    }

    /// Everything counted so far.
    pub fn in_use(&self) -> u64 {
        self.shared.strings.load(Ordering::Relaxed).saturating_add(self.shared.tables.load(Ordering::Relaxed))
    }

    /// Records that `account` now holds `bytes`; refused (and not recorded) if the
    /// total would pass the limit.
    pub fn set(&self, account: Account, bytes: u64) -> Result<(), OverBudget> {
        let slot = self.account(account);
        let others = self.in_use().saturating_sub(slot.load(Ordering::Relaxed));
        let needed = others.saturating_add(bytes);
        if needed > self.shared.limit {
            return Err(OverBudget { needed, limit: self.shared.limit });
        }
        slot.store(bytes, Ordering::Relaxed);
        Ok(())
    }

    /// Adds `bytes` to `account`, if the total stays within the limit.
    pub fn grow(&self, account: Account, bytes: u64) -> Result<(), OverBudget> {
        let now = self.account(account).load(Ordering::Relaxed);
        self.set(account, now.saturating_add(bytes))
    }

    /// Whether `bytes` more would still fit, without taking them.
    pub fn check(&self, bytes: u64) -> Result<(), OverBudget> {
        let needed = self.in_use().saturating_add(bytes);
        if needed > self.shared.limit { Err(OverBudget { needed, limit: self.shared.limit }) } else { Ok(()) }
    }
}

/// Pushes onto a table that counts against `memory`: when the table must grow, the new
/// allocation must fit the budget, and an allocation the system refuses is an error
/// too rather than an abort.
pub fn push<T>(table: &mut Vec<T>, item: T, memory: &Memory) -> Result<(), OverBudget> {
    if table.len() == table.capacity() {
        let more = table.capacity().max(64);
        let bytes = (more * std::mem::size_of::<T>()) as u64;
        memory.grow(Account::Tables, bytes)?;
        table.try_reserve_exact(more).map_err(|_| OverBudget { needed: memory.in_use(), limit: memory.limit() })?;
    }
    table.push(item);
    Ok(())
}

/// Bytes an image of `width` x `height` needs while it is rendered and written.
pub fn image_bytes(width: u32, height: u32) -> u64 {
    u64::from(width) * u64::from(height) * BYTES_PER_PIXEL
}

/// The default budget: half the machine's memory, and half the address space the
/// process may use (`ulimit -v`) beyond what it reserves for stacks.
pub fn default_limit() -> u64 {
    let physical = physical_memory().unwrap_or(FALLBACK_LIMIT * 2);
    let address_space = address_space_limit().unwrap_or(u64::MAX);
    (physical / 2).min(address_space.saturating_sub(ADDRESS_SPACE_RESERVE) / 2).max(64 << 20)
}

/// `MemTotal` from /proc/meminfo.
fn physical_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    kib.checked_mul(1024)
}

/// The soft "Max address space" limit from /proc/self/limits, if there is one.
fn address_space_limit() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/self/limits").ok()?;
    let line = text.lines().find(|l| l.starts_with("Max address space"))?;
    line.trim_start_matches("Max address space").split_whitespace().next()?.parse().ok()
}

/// Reads a size: bytes, or a number with a `K`, `M`, `G` or `T` suffix (powers of 1024,
/// an optional `B` or `iB` after it), such as `512M` or `1.5G`.
pub fn parse_size(s: &str) -> Option<u64> {
    let s = s.trim();
    let digits = s.find(|c: char| !(c.is_ascii_digit() || c == '.')).unwrap_or(s.len());
    let (number, unit) = s.split_at(digits);
    let value: f64 = number.parse().ok()?;
    let unit = unit.trim().to_ascii_uppercase();
    let shift = match unit.trim_end_matches("IB").trim_end_matches('B') {
        "" => 0,
        "K" => 10,
        "M" => 20,
        "G" => 30,
        "T" => 40,
        _ => return None,
    };
    let bytes = value * (1u64 << shift) as f64;
    (bytes.is_finite() && bytes >= 1.0 && bytes < u64::MAX as f64).then_some(bytes as u64)
}

/// A size for people: `512 MiB`, `1.5 GiB`.
pub fn size_text(bytes: u64) -> String {
    const UNITS: [&str; 5] = ["bytes", "KiB", "MiB", "GiB", "TiB"];
    let mut value = bytes as f64;
    let mut unit = 0;
    while value >= 1024.0 && unit + 1 < UNITS.len() {
        value /= 1024.0;
        unit += 1;
    }
    if unit == 0 { format!("{bytes} bytes") } else { format!("{value:.1} {}", UNITS[unit]) }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_read_and_print() {
        assert_eq!(parse_size("1024"), Some(1024));
        assert_eq!(parse_size("512M"), Some(512 << 20));
        assert_eq!(parse_size("1.5G"), Some(3 << 29));
        assert_eq!(parse_size("2GiB"), Some(2 << 30));
        assert_eq!(parse_size("64kb"), Some(64 << 10));
        for bad in ["", "G", "12X", "-1", "0", "1e99T"] {
            assert_eq!(parse_size(bad), None, "{bad}");
        }
        assert_eq!(size_text(1536 << 20), "1.5 GiB");
        assert_eq!(size_text(100), "100 bytes");
    }

    #[test]
    fn accounts_share_one_limit() {
        let m = Memory::new(1000);
        m.set(Account::Strings, 600).unwrap();
        assert_eq!(m.grow(Account::Tables, 500), Err(OverBudget { needed: 1100, limit: 1000 }));
        m.grow(Account::Tables, 400).unwrap();
        // Strings shrinking makes room again.
        m.set(Account::Strings, 100).unwrap();
        m.grow(Account::Tables, 400).unwrap();
        assert_eq!(m.in_use(), 900);
        assert!(m.check(100).is_ok() && m.check(101).is_err());
    }

    #[test]
    fn a_table_that_cannot_grow_is_refused_before_it_grows() {
        let m = Memory::new(64 * 8 + 8);
        let mut table: Vec<u64> = Vec::new();
        for i in 0..64 {
            push(&mut table, i, &m).unwrap();
        }
        assert!(push(&mut table, 64, &m).is_err());
        assert_eq!(table.len(), 64);
    }

    #[test]
    fn the_default_leaves_room() {
        let limit = default_limit();
        assert!(limit >= 64 << 20);
        if let Some(p) = physical_memory() {
            assert!(limit <= p / 2);
        }
    }
}
