//! Running a grid's tasks: one task's commands in order ([`run_task`], what every executor
//! runs), and a local pool of them ([`run_tasks`], `mtlhrl reproduce --jobs N`). Each command is
//! a child process of the `mtlhrl` binary, one training run per process: burn's global RNG
//! makes agents built side by side in one process depend on each other's order.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use crate::error::{Error, Result, io_at};
use crate::reproduce::grid::{Step, Task};

/// `OUTPUT.partial`, where a step writes before its output is renamed into place.
fn partial(output: &Path) -> PathBuf {
    let mut name = output.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

fn remove(path: &Path) -> Result<()> {
    let removed = if path.is_dir() {
        std::fs::remove_dir_all(path)
    } else {
        std::fs::remove_file(path)
    };
    match removed {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(io_at(path)(e)),
        _ => Ok(()),
    }
}

/// Runs one step of a task in `root`, its stderr (and stdout, unless that is its output)
/// appended to `log`.
fn run_step(exe: &Path, root: &Path, step: &Step, log: &Path) -> Result<()> {
    let resume = step
        .resume_when
        .as_ref()
        .is_some_and(|p| root.join(p).exists());
    let args = match (&step.resume, resume) {
        (Some(resume), true) => resume,
        _ => &step.args,
    };
    let output = step.output.as_ref().map(|o| root.join(o));
    if let Some(output) = &output {
        remove(&partial(output))?;
    }
    let mut log_file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(log)
        .map_err(io_at(log))?;
    std::io::Write::write_all(
        &mut log_file,
        format!("$ mtlhrl {}\n", args.join(" ")).as_bytes(),
    )
    .map_err(io_at(log))?;
    let stdout = match (&output, step.stdout) {
        (Some(output), true) => {
            let path = partial(output);
            Stdio::from(std::fs::File::create(&path).map_err(io_at(&path))?)
        }
        _ => Stdio::from(log_file.try_clone().map_err(io_at(log))?),
    };
    let mut command = Command::new(exe);
    command
        .args(args)
        .current_dir(root)
        .stdin(Stdio::null())
        .stdout(stdout)
        .stderr(Stdio::from(log_file));
    #[cfg(target_os = "linux")]
    {
        use std::os::unix::process::CommandExt;
        // SAFETY: prctl is async-signal-safe; it makes the child die with the thread that
        // spawned it, so that killing an executor (a Ray task, a pool) leaves no run behind
        // to race its retry on the same directory.
        unsafe {
            command.pre_exec(|| {
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                Ok(())
            });
        }
    }
    let status = command
        .status()
        .map_err(|e| crate::error::io_on(format!("cannot start {}", exe.display()), e))?;
    if !status.success() {
        return Err(Error::Io(format!(
            "`mtlhrl {}` failed ({status}); its output is in {}",
            args.join(" "),
            log.display()
        )));
    }
    if let Some(output) = &output {
        std::fs::rename(partial(output), output).map_err(io_at(output))?;
    }
    Ok(())
}

/// Runs the steps of `task` that are not done, in the grid directory `root`, with the `mtlhrl`
/// binary `exe`; the commands' messages go to the task's `log.txt`. Idempotent: a done task
/// runs nothing, an interrupted one goes on from its last finished step (training from its
/// checkpoint, bit for bit).
pub fn run_task(exe: &Path, root: &Path, task: &Task) -> Result<()> {
    let dir = root.join(&task.dir);
    std::fs::create_dir_all(&dir).map_err(io_at(&dir))?;
    // One executor of a task at a time: a second one (a retry started while the first still
    // runs, two pools on one grid) waits here, then finds the first one's outputs.
    let lock_path = dir.join(".lock");
    let lock = std::fs::File::create(&lock_path).map_err(io_at(&lock_path))?;
    lock.lock().map_err(io_at(&lock_path))?;
    let log = dir.join("log.txt");
    for step in &task.steps[task.first_pending(root)..] {
        run_step(exe, root, step, &log).map_err(|e| Error::Io(format!("{}: {e}", task.name)))?;
    }
    Ok(())
}

/// The env steps a task's training run has taken, by its `episodes.csv` (0 before the first
/// episode ends; it lags by at most an episode).
pub fn env_steps(root: &Path, task: &Task) -> u64 {
    let text =
        std::fs::read_to_string(root.join(&task.dir).join("episodes.csv")).unwrap_or_default();
    text.lines()
        .rev()
        .find_map(|line| line.split(',').nth(1)?.parse().ok())
        .unwrap_or(0)
}

/// What the pool reports while it runs.
pub enum PoolEvent<'a> {
    /// A task started.
    Started(&'a Task),
    /// A task ended, after this long, with this result.
    Finished(&'a Task, Duration, &'a Result<()>),
    /// Every half second: the running tasks.
    Tick(&'a [&'a Task]),
}

/// Runs `tasks` on `jobs` workers at once (each task's commands in order), calling `observe`
/// from this thread. Returns each task's result, in the order of `tasks`; a failed task does
/// not stop the others.
pub fn run_tasks(
    exe: &Path,
    root: &Path,
    tasks: &[&Task],
    jobs: usize,
    observe: &mut dyn FnMut(PoolEvent),
) -> Vec<Result<()>> {
    enum Message {
        Started(usize),
        Finished(usize, Duration, Result<()>),
    }
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<()>>>> =
        Mutex::new((0..tasks.len()).map(|_| None).collect());
    let (send, receive) = mpsc::channel();
    std::thread::scope(|scope| {
        for _ in 0..jobs.clamp(1, tasks.len().max(1)) {
            let send = send.clone();
            let next = &next;
            scope.spawn(move || {
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(task) = tasks.get(k) else { break };
                    let _ = send.send(Message::Started(k));
                    let start = Instant::now();
                    let result = run_task(exe, root, task);
                    let _ = send.send(Message::Finished(k, start.elapsed(), result));
                }
            });
        }
        drop(send);
        let mut running: Vec<usize> = Vec::new();
        loop {
            match receive.recv_timeout(Duration::from_millis(500)) {
                Ok(Message::Started(k)) => {
                    running.push(k);
                    observe(PoolEvent::Started(tasks[k]));
                }
                Ok(Message::Finished(k, took, result)) => {
                    running.retain(|&r| r != k);
                    observe(PoolEvent::Finished(tasks[k], took, &result));
                    results.lock().expect("no worker panics holding it")[k] = Some(result);
                }
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    let now: Vec<&Task> = running.iter().map(|&k| tasks[k]).collect();
                    observe(PoolEvent::Tick(&now));
                }
                Err(mpsc::RecvTimeoutError::Disconnected) => break,
            }
        }
    });
    results
        .into_inner()
        .expect("the workers are done")
        .into_iter()
        .map(|r| {
            r.unwrap_or_else(|| Err(Error::Io("a worker stopped before its task ended".into())))
        })
        .collect()
}
