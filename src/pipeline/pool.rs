//! The rasterizer threads: one persistent pool per thread count, shared by every
//! context of the process and created the first time a context flushes with that
//! count ([`run`]). Nothing here spawns a thread per draw or per flush.
//!
//! Work is a list of items (the tiles of [`super::binned`]) taken one at a time from a
//! shared queue by the pool's threads and by the calling thread, which works too. A
//! panic in any of them is not lost: the pool's scope waits for every item taken and
//! then resumes the panic on the calling thread.

use std::sync::{Arc, Mutex, PoisonError};

/// Largest rasterizer thread count (`Context::set_threads` clamps to it).
pub const MAX_THREADS: usize = 64;

/// The pools made so far: entry `n` has `n` worker threads (the calling thread being
/// the last of `n + 1`).
static POOLS: Mutex<Vec<Option<Arc<rayon::ThreadPool>>>> = Mutex::new(Vec::new());

/// The shared pool of `workers` threads, made on first use; `None` when the system
/// refuses the threads (the caller then does all the work itself).
fn pool(workers: usize) -> Option<Arc<rayon::ThreadPool>> {
    let mut pools = POOLS.lock().unwrap_or_else(PoisonError::into_inner);
    if pools.len() <= workers {
        pools.resize(workers + 1, None);
    }
    if pools[workers].is_none() {
        pools[workers] = rayon::ThreadPoolBuilder::new()
            .num_threads(workers)
            .thread_name(|i| format!("minigl-raster-{i}"))
            .build()
            .ok()
            .map(Arc::new);
    }
    pools[workers].clone()
}

/// Calls `work` on every item of `items`, spread over `threads` threads (the calling
/// thread one of them); with one thread, or one item, all on the calling thread, in
/// order. Items are independent: the order in which threads take them does not matter.
/// A panic in `work` is resumed on the calling thread once every thread has stopped.
pub fn run<T: Send>(threads: usize, items: Vec<T>, work: impl Fn(T) + Sync) {
    let threads = threads.clamp(1, MAX_THREADS).min(items.len());
    let workers = threads.saturating_sub(1);
    let pool = if workers > 0 { pool(workers) } else { None };
    let Some(pool) = pool else {
        items.into_iter().for_each(work);
        return;
    };
    let queue = Mutex::new(items.into_iter());
    let next = || queue.lock().unwrap_or_else(PoisonError::into_inner).next();
    let drain = || {
        while let Some(item) = next() {
            work(item);
        }
    };
    pool.in_place_scope(|s| {
        for _ in 0..workers {
            s.spawn(|_| drain());
        }
        drain();
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn every_item_is_done_once_on_any_thread_count() {
        for threads in [1, 2, 3, 8] {
            let done: Vec<AtomicUsize> = (0..100).map(|_| AtomicUsize::new(0)).collect();
            run(threads, (0..100).collect(), |i: usize| {
                done[i].fetch_add(1, Ordering::Relaxed);
            });
            assert!(
                done.iter().all(|d| d.load(Ordering::Relaxed) == 1),
                "{threads}"
            );
        }
    }

    #[test]
    fn a_panic_in_a_worker_reaches_the_caller_and_the_pool_still_works() {
        let r = std::panic::catch_unwind(|| {
            run(2, (0..64).collect(), |i: usize| {
                if i == 40 {
                    panic!("item {i}");
                }
            })
        });
        assert!(r.is_err());
        let count = AtomicUsize::new(0);
        run(2, (0..64).collect(), |_: usize| {
            count.fetch_add(1, Ordering::Relaxed);
        });
        assert_eq!(count.load(Ordering::Relaxed), 64);
    }

    #[test]
    fn the_pool_of_a_count_is_made_once() {
        let a = pool(2).expect("threads");
        let b = pool(2).expect("threads");
        assert!(Arc::ptr_eq(&a, &b));
        assert_eq!(a.current_num_threads(), 2);
    }
}
