//! `datetime(Days [, Format])`: a time given as days since 2000-01-01 00:00:00 UTC (what
//! `now` gives), written out with `strftime`'s conversions.
//!
//! ```pov
//! #debug concat("rendered ", datetime(now), "\n")            // 2026-12-25 07:10:00Z
//! #debug datetime(now, "%A %e %B %Y, %H:%M")
//! ```
//!
//! Times are in UTC, the zone the day count is measured in.

/// POV-Ray's default format.
pub const DEFAULT_FORMAT: &str = "%Y-%m-%d %H:%M:%SZ";

/// The conversions `format` understands, for messages.
pub const CONVERSIONS: &str = "%a %A %b %B %C %d %D %e %F %H %I %j %m %M %n %p %R %S %t %T %u %w %y %Y %Z %%";

const WEEKDAYS: [&str; 7] = ["Sunday", "Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday"];
const MONTHS: [&str; 12] = [
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
];

/// A moment broken into calendar fields (UTC, proleptic Gregorian).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Civil {
    year: i64,
    /// 1 to 12.
    month: u32,
    /// 1 to 31.
    day: u32,
    hour: u32,
    minute: u32,
    second: u32,
    /// 0 for Sunday.
    weekday: u32,
    /// 1 to 366.
    day_of_year: u32,
}

/// The calendar fields of `days` after 2000-01-01 00:00:00, to the nearest second.
fn civil(days: f64) -> Civil {
    let seconds = (days * 86_400.0).round() as i64;
    let (day, secs) = (seconds.div_euclid(86_400), seconds.rem_euclid(86_400) as u32);
    // Days from 1970-01-01, then Hinnant's days-to-civil on eras of 400 years.
    let z = day + 10_957 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    let year = yoe + era * 400 + i64::from(m <= 2);
    let leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    const BEFORE: [u32; 12] = [0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334];
    let day_of_year = BEFORE[m as usize - 1] + d + u32::from(leap && m > 2);
    Civil {
        year,
        month: m,
        day: d,
        hour: secs / 3600,
        minute: secs / 60 % 60,
        second: secs % 60,
        // 2000-01-01 was a Saturday.
        weekday: (day + 6).rem_euclid(7) as u32,
        day_of_year,
    }
}

/// `days` written out by `format`; `Err` names the first conversion it does not know.
pub fn format(days: f64, format: &str) -> Result<String, String> {
    let t = civil(days);
    let mut out = String::new();
    let mut chars = format.chars();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let Some(k) = chars.next() else { return Err("%".into()) };
        let hour12 = if t.hour.is_multiple_of(12) { 12 } else { t.hour % 12 };
        let piece = match k {
            'a' => WEEKDAYS[t.weekday as usize][..3].to_string(),
            'A' => WEEKDAYS[t.weekday as usize].to_string(),
            'b' | 'h' => MONTHS[t.month as usize - 1][..3].to_string(),
            'B' => MONTHS[t.month as usize - 1].to_string(),
            'C' => format!("{:02}", t.year.div_euclid(100)),
            'd' => format!("{:02}", t.day),
            'D' => format!("{:02}/{:02}/{:02}", t.month, t.day, t.year.rem_euclid(100)),
            'e' => format!("{:2}", t.day),
            'F' => format!("{}-{:02}-{:02}", t.year, t.month, t.day),
            'H' => format!("{:02}", t.hour),
            'I' => format!("{hour12:02}"),
            'j' => format!("{:03}", t.day_of_year),
            'm' => format!("{:02}", t.month),
            'M' => format!("{:02}", t.minute),
            'n' => "\n".into(),
            'p' => (if t.hour < 12 { "AM" } else { "PM" }).into(),
            'R' => format!("{:02}:{:02}", t.hour, t.minute),
            'S' => format!("{:02}", t.second),
            't' => "\t".into(),
            'T' => format!("{:02}:{:02}:{:02}", t.hour, t.minute, t.second),
            'u' => (if t.weekday == 0 { 7 } else { t.weekday }).to_string(),
            'w' => t.weekday.to_string(),
            'y' => format!("{:02}", t.year.rem_euclid(100)),
            'Y' => t.year.to_string(),
            'Z' => "UTC".into(),
            '%' => "%".into(),
            other => return Err(format!("%{other}")),
        };
        out.push_str(&piece);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_epoch_and_known_dates() {
        assert_eq!(format(0.0, DEFAULT_FORMAT).unwrap(), "2000-01-01 00:00:00Z");
        assert_eq!(format(0.0, "%A %a %B %b %j %w %u").unwrap(), "Saturday Sat January Jan 001 6 6");
        // 2000 is a leap year: day 60 is 29 February, and 366 days on is 2001-01-01.
        assert_eq!(format(59.0, "%F %j").unwrap(), "2000-02-29 060");
        assert_eq!(format(366.0, "%F %A").unwrap(), "2001-01-01 Monday");
        // 2026-12-25 07:30:15 UTC is 9855 days and 27015 seconds after the epoch.
        let t = 9855.0 + 27_015.0 / 86_400.0;
        assert_eq!(format(t, DEFAULT_FORMAT).unwrap(), "2026-12-25 07:30:15Z");
        assert_eq!(format(t, "%I:%M %p, %e %b %y, %D").unwrap(), "07:30 AM, 25 Dec 26, 12/25/26");
        // Before the epoch.
        assert_eq!(format(-1.0, "%F %T").unwrap(), "1999-12-31 00:00:00");
        assert_eq!(format(-0.5, "%F %T %%").unwrap(), "1999-12-31 12:00:00 %");
    }

    #[test]
    fn unknown_conversions_are_named() {
        assert_eq!(format(0.0, "%Y %Q"), Err("%Q".into()));
        assert_eq!(format(0.0, "100%"), Err("%".into()));
    }
}
