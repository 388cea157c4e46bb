//! The bounding tree's blocks, built while the scene is still being read.
//!
//! Every [`BLOCK`] bounded objects, the builder hands their boxes to a thread of its own,
//! which builds their tree ([`Block`]) while evaluation goes on; the tracer then only
//! builds the rest and joins them ([`Bvh::assemble`](crate::geometry::bvh::Bvh::assemble)).
//! With one thread allowed, each block is built in place instead. The blocks are the
//! same either way.

use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::geometry::bvh::{BLOCK, Block, Box32};

/// Runs of boxes waiting for the worker: evaluation waits rather than queue more.
const QUEUED: usize = 1;

/// What the worker gives back: the blocks in order, and the time it spent on them.
type Built = (Vec<Block>, Duration);

/// A run of boxes and the index of its first.
type Run = (Vec<Box32>, usize);

/// The worker thread, and where its runs go.
struct Worker {
    jobs: SyncSender<Run>,
    thread: JoinHandle<Built>,
}

pub struct BlockBuilder {
    /// Objects handed over so far: blocks cover exactly `0..sent`.
    sent: usize,
    /// Whether a thread of its own may build the blocks.
    beside: bool,
    worker: Option<Worker>,
    /// Blocks built in place.
    built: Vec<Block>,
    time: Duration,
}

impl BlockBuilder {
    /// `beside`: build on a thread of their own (when more than one thread may run).
    pub fn new(beside: bool) -> BlockBuilder {
        BlockBuilder { sent: 0, beside, worker: None, built: Vec::new(), time: Duration::ZERO }
    }

    /// Called as boxes are added: hands over the next block once `bounds` holds it.
    pub fn grow(&mut self, bounds: &[Box32]) {
        if bounds.len() - self.sent < BLOCK {
            return;
        }
        let run = &bounds[self.sent..self.sent + BLOCK];
        let first = self.sent;
        self.sent += BLOCK;
        if self.beside && self.worker.is_none() {
            self.worker = spawn();
            self.beside = self.worker.is_some();
        }
        match &self.worker {
            Some(worker) => {
                // The worker only stops when this sender is gone, so the send succeeds.
                let _ = worker.jobs.send((run.to_vec(), first));
            }
            None => {
                let start = Instant::now();
                self.built.push(Block::build(run, first));
                self.time += start.elapsed();
            }
        }
    }

    /// The blocks, in order, the time spent building them, and whether that was on a
    /// thread of their own.
    pub fn finish(self) -> (Vec<Block>, Duration, bool) {
        match self.worker {
            Some(Worker { jobs, thread }) => {
                drop(jobs);
                let (blocks, time) = thread.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
                (blocks, time, true)
            }
            None => (self.built, self.time, false),
        }
    }
}

fn spawn() -> Option<Worker> {
    let (jobs, queue) = sync_channel(QUEUED);
    let thread = std::thread::Builder::new().name("rayscene-bvh".into()).spawn(move || work(queue)).ok()?;
    Some(Worker { jobs, thread })
}

fn work(queue: Receiver<Run>) -> Built {
    let mut blocks = Vec::new();
    let mut time = Duration::ZERO;
    for (run, first) in queue {
        let start = Instant::now();
        blocks.push(Block::build(&run, first));
        time += start.elapsed();
    }
    (blocks, time)
}
