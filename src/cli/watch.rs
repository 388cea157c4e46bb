//! `rayscene watch`: render, then render again whenever the scene or a file it read
//! changes. One render runs at a time; a change during a render cancels it and starts
//! the next. A failed render prints its errors and leaves the last image in place (the
//! image is only ever replaced whole).

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Duration;

use notify::{EventKind, RecursiveMode, Watcher};

use super::args::RenderArgs;
use super::print::{Outcome, err, fail_plain, fail_usage};
use super::render::{self, RunEnd};

/// Changes that arrive this soon after one are taken with it (an editor's save is often
/// several events).
const SETTLE: Duration = Duration::from_millis(60);

enum Message {
    Changed(notify::Event),
    Done(RunEnd),
}

pub fn watch_command(a: RenderArgs) -> Outcome {
    if a.scene.scene.as_os_str() == "-" {
        return fail_usage(
            "`watch` needs a scene file, not standard input",
            "name the scene: `rayscene watch scene.scn`",
        );
    }
    let job = render::plan(&a)?;
    let (tx, rx) = mpsc::channel();
    let changes = tx.clone();
    let watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
        if let Ok(e) = event {
            let _ = changes.send(Message::Changed(e));
        }
    });
    let mut watcher = match watcher {
        Ok(w) => w,
        Err(e) => return fail_plain(&format!("cannot watch files for changes: {e}")),
    };
    let mut files = Files::default();
    files.set(std::slice::from_ref(&a.scene.scene), &mut watcher);
    std::thread::scope(|scope| {
        loop {
            let cancel = Arc::new(AtomicBool::new(false));
            let (done, flag, job) = (tx.clone(), cancel.clone(), &job);
            scope.spawn(move || {
                let _ = done.send(Message::Done(render::run(job, Some(flag))));
            });
            let mut changed = false;
            let end = loop {
                match rx.recv() {
                    Ok(Message::Done(end)) => break end,
                    Ok(Message::Changed(e)) if files.touched_by(&e) => {
                        cancel.store(true, Ordering::Relaxed);
                        changed = true;
                    }
                    Ok(Message::Changed(_)) => {}
                    Err(_) => return Ok(()),
                }
            };
            let mut read = end.read;
            read.push(a.scene.scene.clone());
            files.set(&read, &mut watcher);
            if !changed {
                if !a.quiet {
                    let n = files.count();
                    err(&format!("watching {n} file{} for changes (Ctrl-C to stop)\n", super::print::plural(n)))?;
                }
                loop {
                    match rx.recv() {
                        Ok(Message::Changed(e)) if files.touched_by(&e) => break,
                        Ok(_) => {}
                        Err(_) => return Ok(()),
                    }
                }
            }
            std::thread::sleep(SETTLE);
            while rx.try_recv().is_ok() {}
        }
    })
}

/// The files a render read, and the folders watched for them. Folders are watched
/// rather than files, because editors often save by writing a new file and renaming
/// it over the old one.
#[derive(Default)]
struct Files {
    /// Each file both as given and with links resolved, as events may name either.
    paths: HashSet<PathBuf>,
    count: usize,
    folders: HashSet<PathBuf>,
}

impl Files {
    fn set(&mut self, files: &[PathBuf], watcher: &mut impl Watcher) {
        let absolute: Vec<PathBuf> =
            files.iter().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone())).collect();
        self.paths =
            absolute.iter().flat_map(|p| [p.clone(), p.canonicalize().unwrap_or_else(|_| p.clone())]).collect();
        self.count = absolute.iter().collect::<HashSet<_>>().len();
        let folders: HashSet<PathBuf> = absolute.iter().filter_map(|p| p.parent().map(Path::to_path_buf)).collect();
        for gone in self.folders.difference(&folders) {
            let _ = watcher.unwatch(gone);
        }
        for new in folders.difference(&self.folders) {
            let _ = watcher.watch(new, RecursiveMode::NonRecursive);
        }
        self.folders = folders;
    }

    fn count(&self) -> usize {
        self.count
    }

    /// Whether the event changes one of the files.
    fn touched_by(&self, e: &notify::Event) -> bool {
        if matches!(e.kind, EventKind::Access(_)) {
            return false;
        }
        e.paths.iter().any(|p| self.paths.contains(p) || p.canonicalize().is_ok_and(|c| self.paths.contains(&c)))
    }
}
