//! `--checkpoint`, `--checkpoint-every` and `--resume` of `caustic render`: the samples done so far saved as a
//! part file at the end of a chunk of samples, periodically and on SIGINT/SIGTERM, and a render continued
//! from one.

use super::CliError;
use crate::farm::{Part, RenderIdentity};
use crate::film::Film;
use crate::render::AfterChunk;
use std::ops::{ControlFlow, Range};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// What a checkpoint part carries besides its film and range.
#[derive(Clone)]
pub(super) struct Template {
    /// The render's identity.
    pub identity: RenderIdentity,
    /// The whole render's samples per pixel.
    pub spp: u32,
    /// Terms rendered.
    pub terms: u8,
    /// Output channels.
    pub pixel_format: crate::film::PixelFormat,
    /// When this process started (the part's seconds run from it).
    pub started: Instant,
}

/// The checkpointing of one render: where, how often, and whether a signal asked to stop.
pub(super) struct Checkpoints {
    /// The checkpoint file.
    pub path: PathBuf,
    /// Set by SIGINT or SIGTERM.
    pub stop: Arc<AtomicBool>,
    /// The first error writing a checkpoint (the render stops at it).
    pub error: Arc<Mutex<Option<crate::farm::PartError>>>,
}

/// Sets the returned flag on SIGINT and SIGTERM; a second signal ends the process at once (exit code 1).
pub(super) fn on_signals() -> Result<Arc<AtomicBool>, CliError> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let stop = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM] {
        signal_hook::flag::register_conditional_shutdown(sig, 1, stop.clone())
            .and_then(|_| signal_hook::flag::register(sig, stop.clone()))
            .map_err(|e| CliError::Usage(format!("cannot handle signals for --checkpoint: {e}")))?;
    }
    Ok(stop)
}

/// Reads the checkpoint `path` to resume a render of `identity` over `range`; returns it.
pub(super) fn resume(path: &Path, identity: &RenderIdentity, range: &Range<u32>) -> Result<Part, CliError> {
    let part = Part::read(path)?;
    let name = path.display();
    if let Some((key, this, that)) = part.identity.difference(identity) {
        return Err(CliError::Usage(format!(
            "--resume {name}: the checkpoint is of another render: {key} is {this} there, {that} here"
        )));
    }
    let held = &part.range;
    if held.start != range.start || held.end > range.end {
        return Err(CliError::Usage(format!(
            "--resume {name}: the checkpoint holds samples {}..{}, not a start of {}..{}",
            held.start, held.end, range.start, range.end
        )));
    }
    if held.end == range.end {
        return Err(CliError::Usage(format!(
            "--resume {name}: the checkpoint already holds all samples {}..{}; write its image with `caustic merge OUT {name}`",
            held.start, held.end
        )));
    }
    Ok(part)
}

impl Checkpoints {
    /// The hook that writes `base` (the resumed part, if any) plus the film so far, as samples
    /// `first..next`, every `every` and when a signal arrived, and then ends the render on a signal.
    pub(super) fn hook(&self, template: Template, base: Option<Part>, first: u32, every: Duration) -> AfterChunk {
        let (path, stop, error) = (self.path.clone(), self.stop.clone(), self.error.clone());
        let last = Mutex::new(Instant::now());
        AfterChunk(Arc::new(move |film: &Film, next: u32| {
            let stopping = stop.load(Ordering::SeqCst);
            let Ok(mut last) = last.lock() else { return ControlFlow::Break(()) };
            if !stopping && last.elapsed() < every {
                return ControlFlow::Continue(());
            }
            let written = checkpoint(&template, base.as_ref(), film, first..next).and_then(|p| p.write(&path));
            *last = Instant::now();
            if let Err(e) = written {
                if let Ok(mut slot) = error.lock() {
                    slot.get_or_insert(e);
                }
                return ControlFlow::Break(());
            }
            if stopping {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        }))
    }
}

/// The part of samples `range`: `base`'s samples and the film's.
fn checkpoint(
    t: &Template,
    base: Option<&Part>,
    film: &Film,
    range: Range<u32>,
) -> Result<Part, crate::farm::PartError> {
    let seconds = t.started.elapsed().as_secs_f64();
    let (film, stats, start, seconds) = match base {
        Some(b) => {
            let mut sum = b.film.clone();
            sum.try_merge(film)
                .map_err(|e| crate::farm::PartError { path: PathBuf::from("(checkpoint)"), problem: e.into() })?;
            (sum, b.stats.clone(), b.range.start, b.seconds + seconds)
        }
        None => (film.clone(), Default::default(), range.start, seconds),
    };
    let (identity, spp, terms, pixel_format) = (t.identity.clone(), t.spp, t.terms, t.pixel_format);
    Ok(Part { identity, range: start..range.end, spp, terms, pixel_format, stats, seconds, film })
}
