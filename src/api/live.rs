//! Live episodes, for the browser client: the server drives one of its envs with a controller,
//! paced at a multiple of real time or as fast as it steps, and streams every step as
//! Server-Sent Events. The browser never does physics; the env stays an ordinary env
//! (`GET /v1/envs/{id}/state` reads the same state the frames show).

use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use axum::Json;
use axum::extract::{Path, State};
use axum::http::StatusCode;
use axum::response::sse::{Event, KeepAlive, Sse};
use tokio::sync::{Notify, broadcast};

use crate::api::dto::{
    EnvId, LiveEvent, LiveFrame, LiveReply, LiveRequest, MAX_LIVE_SPEED, MAX_LIVE_STEPS,
};
use crate::api::error::{ApiError, ApiJson, BodyErrors, ErrorReply, TokenErrors};
use crate::api::store::{Env, EnvStore, SessionHandle, lock};
use crate::api::{AppState, ENVS, blocking};
use crate::control::Controller;
use crate::plant::{Plant, ResetOptions, StepInfo};

/// The pacing loop's period: a frame batch per tick at most.
const TICK: Duration = Duration::from_millis(16);
/// Stepping time per tick, shared by the episodes playing: half a core at most in all,
/// whatever their number and pace.
const TICK_WORK: Duration = Duration::from_millis(8);
/// Most steps per tick.
const MAX_TICK_STEPS: usize = 20_000;
/// Most frames one event carries (about 1000 a second at most): a faster episode's frames are
/// thinned evenly, its last frame always kept.
const MAX_EVENT_FRAMES: usize = 16;
/// Most frames the reply to a request of `steps` streams (the same thinning).
const MAX_STEPPED_FRAMES: usize = 1000;
/// A real-time pace further behind than this (a slow machine) forgets the backlog.
const MAX_LAG_S: f64 = 0.5;

impl LiveFrame {
    fn of(info: StepInfo, reward: Option<f64>, done: bool) -> Self {
        Self {
            step: info.step,
            time: info.time,
            state: info.state,
            reference: info.reference,
            error: info.error,
            action: info.applied_action,
            reward,
            disturbance_active: info.disturbance_active,
            diverged: info.diverged,
            done: done || info.diverged,
            contacts: info.contacts,
        }
    }
}

/// What a live episode's stream carries.
#[derive(Clone, Debug)]
enum Update {
    /// Steps, oldest first.
    Frames(Arc<Vec<LiveFrame>>),
    /// The controller or the plant failed; the episode paused.
    Failed(String),
}

/// What the pacing loop and the requests share.
struct Episode {
    controller: Box<dyn Controller>,
    controller_name: String,
    observation: Vec<f64>,
    playing: bool,
    speed: f64,
    fastest: bool,
    offset: Vec<f64>,
    last: LiveFrame,
    /// Bumped by every change of pace, so the loop measures real time afresh.
    pace: u64,
}

/// One env's live episode.
struct Driver {
    env_id: String,
    session: SessionHandle,
    dt: f64,
    episode: Mutex<Episode>,
    updates: broadcast::Sender<Update>,
    wake: Notify,
    stopped: AtomicBool,
}

/// `n` frames thinned to at most `most`, evenly, the last one kept.
fn thin(frames: Vec<LiveFrame>, most: usize) -> Vec<LiveFrame> {
    if frames.len() <= most {
        return frames;
    }
    let stride = frames.len().div_ceil(most);
    let last = frames.len() - 1;
    frames
        .into_iter()
        .enumerate()
        .filter(|(k, _)| (last - k).is_multiple_of(stride))
        .map(|(_, f)| f)
        .collect()
}

impl Episode {
    fn reply(&self, env_id: &str) -> LiveReply {
        LiveReply {
            env_id: env_id.to_string(),
            controller: self.controller_name.clone(),
            playing: self.playing,
            speed: self.speed,
            fastest: self.fastest,
            action_offset: self.offset.clone(),
            frame: self.last.clone(),
        }
    }

    /// Applies the pace members of `request` (a change of pace restarts the real-time clock).
    fn set_pace(&mut self, request: &LiveRequest) {
        if let Some(playing) = request.playing {
            self.playing = playing && !self.last.done;
        }
        if let Some(speed) = request.speed {
            self.speed = speed;
        }
        if let Some(fastest) = request.fastest {
            self.fastest = fastest;
        }
        if let Some(offset) = &request.action_offset {
            self.offset = offset.clone();
        }
        self.pace += 1;
    }
}

impl Driver {
    fn reply(&self) -> LiveReply {
        lock(&self.episode).reply(&self.env_id)
    }

    fn stop(&self) {
        self.stopped.store(true, Ordering::SeqCst);
        self.wake.notify_one();
    }

    /// Takes up to `steps` control steps of `episode` (this driver's, locked), for at most
    /// `budget`, stopping at the episode's end, and streams them (thinned to `most`) before the
    /// lock is released, so the stream's order is the episode's. A failure pauses the episode
    /// and is streamed too.
    fn step_locked(
        &self,
        episode: &mut Episode,
        steps: usize,
        budget: Duration,
        most: usize,
    ) -> Result<(), ApiError> {
        let mut session = lock(&self.session);
        session.last_used = Instant::now();
        let Env::Single(plant) = &mut session.env else {
            return Err(ApiError::internal());
        };
        let start = Instant::now();
        let mut frames = Vec::new();
        let mut failure = None;
        while frames.len() < steps && !episode.last.done {
            let action = episode
                .controller
                .act(&episode.observation, episode.last.time)
                .map(|mut action| {
                    for (a, offset) in action.iter_mut().zip(&episode.offset) {
                        *a += offset;
                    }
                    action
                });
            let step = match action.and_then(|action| plant.step(&action)) {
                Ok(step) => step,
                Err(e) => {
                    failure = Some(ApiError::from(e));
                    break;
                }
            };
            let done = step.terminated || step.truncated;
            episode.observation = step.observation;
            episode.last = LiveFrame::of(step.info, Some(step.reward), done);
            frames.push(episode.last.clone());
            if start.elapsed() >= budget {
                break;
            }
        }
        if episode.last.done {
            episode.playing = false;
        }
        // No subscriber is no error: the page may open its stream later.
        if !frames.is_empty() {
            let _ = self
                .updates
                .send(Update::Frames(Arc::new(thin(frames, most))));
        }
        match failure {
            Some(error) => {
                episode.playing = false;
                let _ = self.updates.send(Update::Failed(error.message.clone()));
                Err(error)
            }
            None => Ok(()),
        }
    }

    /// Takes `steps` steps now (a request's).
    fn advance(&self, steps: usize) -> Result<LiveReply, ApiError> {
        let mut episode = lock(&self.episode);
        self.step_locked(&mut episode, steps, Duration::MAX, MAX_STEPPED_FRAMES)?;
        Ok(episode.reply(&self.env_id))
    }

    /// One tick of the pacing loop, with `share` of the tick's stepping time: the steps due
    /// since `origin` (the wall clock, simulated time and pace at which the current real-time
    /// stretch began), or as many as fit when fastest. Returns whether it plays on, and the
    /// origin to measure the next tick from.
    fn tick(&self, origin: Option<Origin>, share: u32) -> (bool, Option<Origin>) {
        let mut guard = lock(&self.episode);
        let episode = &mut *guard;
        if !episode.playing {
            return (false, None);
        }
        let (now, time) = (Instant::now(), episode.last.time);
        let (steps, origin) = if episode.fastest {
            (MAX_TICK_STEPS, None)
        } else {
            let mut origin = origin.filter(|o| o.pace == episode.pace).unwrap_or(Origin {
                wall: now,
                simulated: time,
                pace: episode.pace,
            });
            let mut due = origin.simulated + origin.wall.elapsed().as_secs_f64() * episode.speed;
            if due - time > MAX_LAG_S * episode.speed.max(1.0) {
                origin = Origin {
                    wall: now,
                    simulated: time,
                    pace: episode.pace,
                };
                due = time;
            }
            let steps = ((due - time) / self.dt).floor().max(0.0) as usize;
            (steps.min(MAX_TICK_STEPS), Some(origin))
        };
        if steps > 0 {
            // A failure is streamed and pauses the episode.
            let _ = self.step_locked(episode, steps, TICK_WORK / share, MAX_EVENT_FRAMES);
        }
        (episode.playing, origin)
    }
}

/// Where the current real-time stretch of an episode began.
#[derive(Clone, Copy, Debug)]
struct Origin {
    wall: Instant,
    simulated: f64,
    pace: u64,
}

/// The live episodes of a server, one per env at most.
#[derive(Default)]
pub struct LiveEpisodes {
    drivers: Mutex<HashMap<String, Arc<Driver>>>,
    /// Episodes whose pacing loop is playing now (they share [`TICK_WORK`]).
    playing: AtomicUsize,
    shutting_down: AtomicBool,
}

impl LiveEpisodes {
    fn get(&self, env_id: &str) -> Option<Arc<Driver>> {
        lock(&self.drivers).get(env_id).cloned()
    }

    /// Stops the env's episode, if it has one (the env is deleted, or the client asked);
    /// whether it had one.
    pub fn remove(&self, env_id: &str) -> bool {
        let driver = lock(&self.drivers).remove(env_id);
        if let Some(driver) = &driver {
            driver.stop();
        }
        driver.is_some()
    }

    /// Whether env `env_id` is driven live now.
    pub fn drives(&self, env_id: &str) -> bool {
        lock(&self.drivers).contains_key(env_id)
    }

    /// Registers a new episode (stopping one it replaces), unless the server is stopping.
    fn insert(&self, driver: Arc<Driver>) -> Result<(), ApiError> {
        let mut drivers = lock(&self.drivers);
        if self.shutting_down.load(Ordering::SeqCst) {
            return Err(shutting_down());
        }
        if let Some(old) = drivers.insert(driver.env_id.clone(), driver) {
            old.stop();
        }
        Ok(())
    }

    /// Stops every episode, ending their streams (a graceful stop waits for open responses).
    pub fn shutdown(&self) {
        let mut drivers = lock(&self.drivers);
        self.shutting_down.store(true, Ordering::SeqCst);
        for (_, driver) in drivers.drain() {
            driver.stop();
        }
    }
}

fn shutting_down() -> ApiError {
    ApiError::new(
        StatusCode::SERVICE_UNAVAILABLE,
        "shutting_down",
        "the server is stopping",
    )
}

/// The controller `name` for `plant`: a model-based one with the plant file's controller
/// settings, or a training run's latest checkpoint (`run:ID`).
fn controller_for(
    state: &AppState,
    name: &str,
    plant: &dyn Plant,
) -> Result<Box<dyn Controller>, ApiError> {
    let config = crate::eval::run::RunConfig::load(&plant.spec().id, None, &[], None)?;
    if name.starts_with("run:") {
        let runs = crate::api::runs::manager(state)?;
        return Ok(runs.controller(name, plant, &config.controller)?);
    }
    Ok(crate::control::build_controller(
        name,
        plant,
        &config.controller,
    )?)
}

fn invalid(message: impl Into<String>) -> ApiError {
    ApiError::new(StatusCode::UNPROCESSABLE_ENTITY, "invalid_body", message)
}

/// Checks what a request asks for, before anything changes.
fn check(request: &LiveRequest, action_dim: usize) -> Result<(), ApiError> {
    if let Some(speed) = request.speed
        && !(speed > 0.0 && speed <= MAX_LIVE_SPEED)
    {
        return Err(invalid(format!(
            "`speed` is in (0, {MAX_LIVE_SPEED}] simulated seconds per wall second"
        )));
    }
    if request
        .steps
        .is_some_and(|n| !(1..=MAX_LIVE_STEPS).contains(&n))
    {
        return Err(invalid(format!("`steps` is 1 to {MAX_LIVE_STEPS}")));
    }
    if request
        .controller
        .as_ref()
        .is_some_and(|c| !(1..=128).contains(&c.chars().count()))
    {
        return Err(invalid("`controller` is 1 to 128 characters"));
    }
    if let Some(offset) = &request.action_offset {
        crate::error::check_vector("action_offset", offset, action_dim)?;
    }
    Ok(())
}

/// Refuses `steps` steps of nominal cost `step_cost_ns` each over the per-request physics budget
/// (`--max-step-ms`), as every route that steps does.
fn check_budget(steps: u64, step_cost_ns: f64, max_step_ms: f64) -> Result<(), ApiError> {
    let cost_ms = steps as f64 * step_cost_ns / 1e6;
    if cost_ms > max_step_ms {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "over_budget",
            format!(
                "steps: {steps} steps would cost about {cost_ms:.1} ms of physics, over the \
                 service's per-request budget of {max_step_ms} ms (--max-step-ms): at most {} \
                 steps of this env a request",
                (max_step_ms * 1e6 / step_cost_ns).floor()
            ),
        ));
    }
    Ok(())
}

/// Applies `request` to the env's live episode, or builds a new one (not yet registered): the
/// blocking part of `POST /v1/envs/{env_id}/live`. Everything is checked, and the controller
/// built, before anything changes. Returns the driver and whether it is new.
fn apply(
    state: &AppState,
    env_id: &str,
    request: &LiveRequest,
) -> Result<(Arc<Driver>, bool), ApiError> {
    let session = state.store.get(env_id)?;
    let existing = state
        .live
        .get(env_id)
        .filter(|d| Arc::ptr_eq(&d.session, &session));
    // The episode, then the session: the pacing loop's order. Held together, so that the reset,
    // the episode's new start and its new pace are one change to the loop.
    let mut episode = existing.as_ref().map(|d| lock(&d.episode));
    let mut guard = lock(&session);
    let step_cost_ns = guard.step_cost_ns;
    let Env::Single(plant) = &mut guard.env else {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "vector_env",
            "a live episode drives a single env (one created without `num_envs`)",
        ));
    };
    let (action_dim, dt) = (plant.spec().action_space.dim(), plant.spec().dt);
    check(request, action_dim)?;
    if let Some(steps) = request.steps {
        check_budget(steps, step_cost_ns, state.limits.max_step_ms)?;
    }
    let name = request
        .controller
        .clone()
        .or_else(|| episode.as_ref().map(|e| e.controller_name.clone()))
        .unwrap_or_else(|| "reference".into());
    let restart = episode.is_none() || request.controller.is_some() || request.seed.is_some();
    let controller = match restart {
        true => Some(controller_for(state, &name, plant.as_ref())?),
        false => None,
    };
    let restarted = match controller {
        Some(mut controller) => {
            let seed = request.seed.unwrap_or(0);
            let reset = plant.reset(Some(seed), &ResetOptions::default())?;
            controller.episode_model(plant.true_dynamics())?;
            controller.reset(seed);
            Some((controller, reset))
        }
        None => None,
    };
    drop(guard);
    if let (Some(driver), Some(episode)) = (&existing, episode.as_mut()) {
        if let Some((controller, reset)) = restarted {
            episode.controller = controller;
            episode.controller_name = name;
            episode.observation = reset.observation;
            episode.last = LiveFrame::of(reset.info, None, false);
            let _ = driver
                .updates
                .send(Update::Frames(Arc::new(vec![episode.last.clone()])));
        }
        episode.set_pace(request);
        driver.wake.notify_one();
        return Ok((driver.clone(), false));
    }
    let Some((controller, reset)) = restarted else {
        return Err(ApiError::internal());
    };
    let mut episode = Episode {
        controller,
        controller_name: name,
        observation: reset.observation,
        playing: false,
        speed: 1.0,
        fastest: false,
        offset: vec![0.0; action_dim],
        last: LiveFrame::of(reset.info, None, false),
        pace: 0,
    };
    episode.set_pace(request);
    let (updates, _) = broadcast::channel(256);
    let driver = Arc::new(Driver {
        env_id: env_id.to_string(),
        session,
        dt,
        episode: Mutex::new(episode),
        updates,
        wake: Notify::new(),
        stopped: AtomicBool::new(false),
    });
    Ok((driver, true))
}

/// The pacing loop of one episode, until it is stopped or its env is gone.
async fn drive(driver: Arc<Driver>, store: Arc<EnvStore>, live: Arc<LiveEpisodes>) {
    let mut origin = None;
    let mut counted = false;
    loop {
        let alive = store
            .get(&driver.env_id)
            .is_ok_and(|s| Arc::ptr_eq(&s, &driver.session));
        if driver.stopped.load(Ordering::SeqCst) || !alive {
            break;
        }
        let tick = Instant::now();
        let share = live.playing.load(Ordering::SeqCst).max(1) as u32;
        let d = driver.clone();
        let (playing, next) = blocking(move || Ok(d.tick(origin, share)))
            .await
            .unwrap_or((false, None));
        origin = next;
        if playing != counted {
            match playing {
                true => live.playing.fetch_add(1, Ordering::SeqCst),
                false => live.playing.fetch_sub(1, Ordering::SeqCst),
            };
            counted = playing;
        }
        if playing {
            tokio::time::sleep_until((tick + TICK).into()).await;
        } else {
            // A request that changes the pace wakes it; the timeout notices a deleted env.
            let _ = tokio::time::timeout(Duration::from_millis(500), driver.wake.notified()).await;
        }
    }
    if counted {
        live.playing.fetch_sub(1, Ordering::SeqCst);
    }
    let mut drivers = lock(&live.drivers);
    if drivers
        .get(&driver.env_id)
        .is_some_and(|d| Arc::ptr_eq(d, &driver))
    {
        drivers.remove(&driver.env_id);
    }
}

/// The env's live episode, or 404 `no_live_episode`.
fn driver(state: &AppState, env_id: &str) -> Result<Arc<Driver>, ApiError> {
    let session = state.store.get(env_id)?;
    state
        .live
        .get(env_id)
        .filter(|d| Arc::ptr_eq(&d.session, &session))
        .ok_or_else(|| {
            ApiError::new(
                StatusCode::NOT_FOUND,
                "no_live_episode",
                format!(
                    "env '{env_id}' has no live episode: POST /v1/envs/{env_id}/live starts one"
                ),
            )
        })
}

/// `POST /v1/envs/{env_id}/live`: starts or changes the env's live episode, and steps it.
#[utoipa::path(post, path = "/v1/envs/{env_id}/live", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    request_body(content = LiveRequest,
        example = json!({"controller": "reference", "seed": 0, "playing": true, "speed": 1.0})),
    responses(
        (status = 200, description = "The episode, changed", body = LiveReply),
        (status = 201, description = "The episode, started (the env reset with `seed`)", body = LiveReply,
            links(
                ("events" = (operation_id = "live_events",
                    parameters(("env_id" = "$response.body#/env_id")),
                    description = "The episode's frames as they happen")),
                ("status" = (operation_id = "live_status",
                    parameters(("env_id" = "$response.body#/env_id")),
                    description = "The episode's settings and latest frame")),
                ("stop" = (operation_id = "stop_live",
                    parameters(("env_id" = "$response.body#/env_id")),
                    description = "Stop driving the env")),
            )),
        BodyErrors,
        TokenErrors,
        (status = 404, description = "Unknown env, controller or run (`unknown_env`, `unknown_controller`, `unknown_run`)", body = ErrorReply),
        (status = 409, description = "The run has no checkpoint yet (`conflict`)", body = ErrorReply),
        (status = 422, description = "Bad body, a vector env, an offset of the wrong length or not finite, more steps than the per-request physics budget (`invalid_body`, `vector_env`, `wrong_shape`, `non_finite`, `over_budget`, `invalid_config`)", body = ErrorReply),
        (status = 503, description = "A `run:ID` controller on a server without runs (`no_runs`)", body = ErrorReply),
    ))]
pub async fn live_episode(
    State(state): State<AppState>,
    Path(EnvId { env_id }): Path<EnvId>,
    ApiJson(request): ApiJson<LiveRequest>,
) -> Result<(StatusCode, Json<LiveReply>), ApiError> {
    if state.live.shutting_down.load(Ordering::SeqCst) {
        return Err(shutting_down());
    }
    let steps = request.steps;
    let s = state.clone();
    let (driver, new) = blocking(move || apply(&s, &env_id, &request)).await?;
    if new {
        state.live.insert(driver.clone())?;
        tokio::spawn(drive(
            driver.clone(),
            state.store.clone(),
            state.live.clone(),
        ));
    }
    // Steps after the episode is registered: a failure mid-way leaves it paused where it failed,
    // and says so on its stream.
    let d = driver.clone();
    let reply = blocking(move || match steps {
        Some(steps) => d.advance(steps as usize),
        None => Ok(d.reply()),
    })
    .await?;
    let status = if new {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, Json(reply)))
}

/// `GET /v1/envs/{env_id}/live`: the episode's settings and latest frame.
#[utoipa::path(get, path = "/v1/envs/{env_id}/live", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 200, description = "The episode", body = LiveReply),
        TokenErrors,
        (status = 404, description = "Unknown env, or none live (`unknown_env`, `no_live_episode`)", body = ErrorReply),
    ))]
pub async fn live_status(
    State(state): State<AppState>,
    Path(EnvId { env_id }): Path<EnvId>,
) -> Result<Json<LiveReply>, ApiError> {
    let driver = driver(&state, &env_id)?;
    Ok(Json(blocking(move || Ok(driver.reply())).await?))
}

/// `DELETE /v1/envs/{env_id}/live`: stops driving the env (the env stays as it is).
#[utoipa::path(delete, path = "/v1/envs/{env_id}/live", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 204, description = "Stopped"),
        TokenErrors,
        (status = 404, description = "Unknown env, or none live (`unknown_env`, `no_live_episode`)", body = ErrorReply),
    ))]
pub async fn stop_live(
    State(state): State<AppState>,
    Path(EnvId { env_id }): Path<EnvId>,
) -> Result<StatusCode, ApiError> {
    driver(&state, &env_id)?;
    state.live.remove(&env_id);
    Ok(StatusCode::NO_CONTENT)
}

/// `GET /v1/envs/{env_id}/live/events`: Server-Sent Events: `frames` (a JSON array of steps,
/// oldest first; the latest step first of all), `lagged` (this reader fell behind and missed
/// that many batches), `failed` (the controller or plant failed; the episode paused). It ends
/// when the episode is stopped, its env is gone, or the server stops.
#[utoipa::path(get, path = "/v1/envs/{env_id}/live/events", tag = ENVS, security(("bearer" = [])),
    params(EnvId),
    responses(
        (status = 200, description = "The event stream", body = LiveEvent, content_type = "text/event-stream"),
        TokenErrors,
        (status = 404, description = "Unknown env, or none live (`unknown_env`, `no_live_episode`)", body = ErrorReply),
    ))]
pub async fn live_events(
    State(state): State<AppState>,
    Path(EnvId { env_id }): Path<EnvId>,
) -> Result<Sse<impl futures_util::Stream<Item = Result<Event, std::convert::Infallible>>>, ApiError>
{
    let driver = driver(&state, &env_id)?;
    // Subscribed under the episode's lock, which every step's frames are sent under: the first
    // frame is the latest, and every later batch comes after it.
    let (receiver, first) = blocking(move || {
        let episode = lock(&driver.episode);
        Ok((driver.updates.subscribe(), vec![episode.last.clone()]))
    })
    .await?;
    let frames = |frames: &[LiveFrame]| {
        Event::default()
            .event("frames")
            .data(serde_json::to_string(frames).unwrap_or_default())
    };
    let first = frames(&first);
    let stream = futures_util::stream::unfold(
        (receiver, Some(first)),
        move |(mut receiver, first)| async move {
            if let Some(first) = first {
                return Some((Ok(first), (receiver, None)));
            }
            let event = match receiver.recv().await {
                Ok(Update::Frames(batch)) => frames(&batch),
                Ok(Update::Failed(message)) => Event::default().event("failed").data(message),
                Err(broadcast::error::RecvError::Lagged(n)) => {
                    Event::default().event("lagged").data(n.to_string())
                }
                Err(broadcast::error::RecvError::Closed) => return None,
            };
            Some((Ok(event), (receiver, None)))
        },
    );
    Ok(Sse::new(stream).keep_alive(KeepAlive::default()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(step: usize) -> LiveFrame {
        LiveFrame {
            step,
            time: step as f64,
            state: vec![],
            reference: vec![],
            error: vec![],
            action: None,
            reward: None,
            disturbance_active: false,
            diverged: false,
            done: false,
            contacts: None,
        }
    }

    #[test]
    fn thinning_keeps_the_last_frame_and_an_even_stride() {
        let steps = |frames: Vec<LiveFrame>| frames.iter().map(|f| f.step).collect::<Vec<_>>();
        assert_eq!(
            steps(thin((0..5).map(frame).collect(), 16)),
            [0, 1, 2, 3, 4]
        );
        assert_eq!(steps(thin((0..10).map(frame).collect(), 4)), [0, 3, 6, 9]);
        let thinned = steps(thin((0..1000).map(frame).collect(), 16));
        assert!(thinned.len() <= 16, "{thinned:?}");
        assert_eq!(thinned.last(), Some(&999));
        assert!(thinned.windows(2).all(|w| w[1] - w[0] == 63), "{thinned:?}");
    }
}
