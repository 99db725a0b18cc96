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

use crate::api::dto::{EnvId, LiveFrame, LiveReply, LiveRequest, MAX_LIVE_SPEED, MAX_LIVE_STEPS};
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

impl Driver {
    fn reply(&self) -> LiveReply {
        let episode = lock(&self.episode);
        LiveReply {
            env_id: self.env_id.clone(),
            controller: episode.controller_name.clone(),
            playing: episode.playing,
            speed: episode.speed,
            fastest: episode.fastest,
            action_offset: episode.offset.clone(),
            frame: episode.last.clone(),
        }
    }

    /// Takes up to `steps` control steps, for at most `budget`; stops at the episode's end.
    fn advance(&self, steps: usize, budget: Duration) -> Result<Vec<LiveFrame>, ApiError> {
        let mut guard = lock(&self.episode);
        let episode = &mut *guard;
        let mut session = lock(&self.session);
        session.last_used = Instant::now();
        let Env::Single(plant) = &mut session.env else {
            return Err(ApiError::internal());
        };
        let start = Instant::now();
        let mut frames = Vec::new();
        while frames.len() < steps && !episode.last.done {
            let mut action = episode
                .controller
                .act(&episode.observation, episode.last.time)?;
            for (a, offset) in action.iter_mut().zip(&episode.offset) {
                *a += offset;
            }
            let step = plant.step(&action)?;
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
        Ok(frames)
    }

    fn publish(&self, frames: Vec<LiveFrame>, most: usize) {
        if !frames.is_empty() {
            // No subscriber is no error: the page may open its stream later.
            let _ = self
                .updates
                .send(Update::Frames(Arc::new(thin(frames, most))));
        }
    }

    fn fail(&self, error: &ApiError) {
        lock(&self.episode).playing = false;
        let _ = self.updates.send(Update::Failed(error.message.clone()));
    }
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

    fn remove(&self, env_id: &str) -> Option<Arc<Driver>> {
        let driver = lock(&self.drivers).remove(env_id);
        if let Some(driver) = &driver {
            driver.stopped.store(true, Ordering::SeqCst);
            driver.wake.notify_one();
        }
        driver
    }

    /// Stops every episode, ending their streams (a graceful stop waits for open responses).
    pub fn shutdown(&self) {
        self.shutting_down.store(true, Ordering::SeqCst);
        let ids: Vec<String> = lock(&self.drivers).keys().cloned().collect();
        for id in ids {
            self.remove(&id);
        }
    }
}

/// The controller `name` for `plant`: a model-based one with the plant file's controller
/// settings, or a training run's latest checkpoint (`run:ID`).
fn controller_for(
    state: &AppState,
    name: &str,
    plant: &dyn Plant,
) -> Result<Box<dyn Controller>, ApiError> {
    let id = &plant.spec().id;
    match name.strip_prefix("run:") {
        Some(run) => {
            let runs = state.runs.as_ref().ok_or_else(|| {
                ApiError::new(
                    StatusCode::SERVICE_UNAVAILABLE,
                    "no_runs",
                    "this server has no training runs (it was started without a data dir)",
                )
            })?;
            let dir = runs.checkpoint_of(run, id)?;
            Ok(crate::learn::train::load_live_policy(&dir)?.0)
        }
        None => {
            let config = crate::eval::run::RunConfig::load(id, None, &[], None)?;
            Ok(crate::control::build_controller(
                name,
                plant,
                &config.controller,
            )?)
        }
    }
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

/// Applies `request` to the env's live episode (starting one if it has none): the blocking
/// part of `POST /v1/envs/{env_id}/live`. Returns the driver and whether it is new.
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
    // Read before the session is locked: the pacing loop locks the episode, then the session.
    let name = request
        .controller
        .clone()
        .or_else(|| {
            existing
                .as_ref()
                .map(|d| lock(&d.episode).controller_name.clone())
        })
        .unwrap_or_else(|| "reference".into());
    let mut guard = lock(&session);
    let step_cost_ns = guard.step_cost_ns;
    let Env::Single(plant) = &mut guard.env else {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            "vector_env",
            "a live episode drives a single env (one created without `num_envs`)",
        ));
    };
    check(request, plant.spec().action_space.dim())?;
    if let Some(steps) = request.steps {
        check_budget(steps, step_cost_ns, state.limits.max_step_ms)?;
    }
    let restart = existing.is_none() || request.controller.is_some() || request.seed.is_some();
    // Built before the reset, so a bad controller changes nothing.
    let controller = if restart {
        Some(controller_for(state, &name, plant.as_ref())?)
    } else {
        None
    };
    let restarted = match controller {
        Some(mut controller) => {
            let seed = request.seed.unwrap_or(0);
            let reset = plant.reset(Some(seed), &ResetOptions::default())?;
            controller.reset(seed);
            Some((controller, reset))
        }
        None => None,
    };
    let action_dim = plant.spec().action_space.dim();
    let dt = plant.spec().dt;
    drop(guard);
    let (driver, new) = match existing {
        Some(driver) => (driver, false),
        None => {
            let (updates, _) = broadcast::channel(256);
            let Some((controller, reset)) = restarted else {
                return Err(ApiError::internal());
            };
            let driver = Arc::new(Driver {
                env_id: env_id.to_string(),
                session,
                dt,
                episode: Mutex::new(Episode {
                    controller,
                    controller_name: name.clone(),
                    observation: reset.observation,
                    playing: false,
                    speed: 1.0,
                    fastest: false,
                    offset: vec![0.0; action_dim],
                    last: LiveFrame::of(reset.info, None, false),
                    pace: 0,
                }),
                updates,
                wake: Notify::new(),
                stopped: AtomicBool::new(false),
            });
            return Ok((driver, true));
        }
    };
    let mut episode = lock(&driver.episode);
    if let Some((controller, reset)) = restarted {
        episode.controller = controller;
        episode.controller_name = name;
        episode.observation = reset.observation;
        episode.last = LiveFrame::of(reset.info, None, false);
        let _ = driver
            .updates
            .send(Update::Frames(Arc::new(vec![episode.last.clone()])));
    }
    drop(episode);
    set_pace(&driver, request);
    Ok((driver, new))
}

fn set_pace(driver: &Driver, request: &LiveRequest) {
    let mut episode = lock(&driver.episode);
    if let Some(playing) = request.playing {
        episode.playing = playing && !episode.last.done;
    }
    if let Some(speed) = request.speed {
        episode.speed = speed;
    }
    if let Some(fastest) = request.fastest {
        episode.fastest = fastest;
    }
    if let Some(offset) = &request.action_offset {
        episode.offset = offset.clone();
    }
    episode.pace += 1;
    drop(episode);
    driver.wake.notify_one();
}

/// The pacing loop of one episode, until it is removed or its env is gone.
async fn drive(driver: Arc<Driver>, store: Arc<EnvStore>, live: Arc<LiveEpisodes>) {
    // (wall clock, simulated time, pace) at which the current real-time stretch began.
    let mut origin: Option<(Instant, f64, u64)> = None;
    let mut counted = false;
    loop {
        let alive = store
            .get(&driver.env_id)
            .is_ok_and(|s| Arc::ptr_eq(&s, &driver.session));
        if driver.stopped.load(Ordering::SeqCst) || !alive {
            break;
        }
        let (playing, speed, fastest, time, pace) = {
            let e = lock(&driver.episode);
            (e.playing, e.speed, e.fastest, e.last.time, e.pace)
        };
        if playing != counted {
            match playing {
                true => live.playing.fetch_add(1, Ordering::SeqCst),
                false => live.playing.fetch_sub(1, Ordering::SeqCst),
            };
            counted = playing;
        }
        if !playing {
            origin = None;
            // A request that changes the pace wakes it; the timeout notices a deleted env.
            let _ = tokio::time::timeout(Duration::from_millis(500), driver.wake.notified()).await;
            continue;
        }
        let tick = Instant::now();
        let steps = if fastest {
            MAX_TICK_STEPS
        } else {
            if origin.is_none_or(|o| o.2 != pace) {
                origin = Some((tick, time, pace));
            }
            let (wall, simulated, _) = origin.unwrap_or((tick, time, pace));
            let due = simulated + wall.elapsed().as_secs_f64() * speed;
            if due - time > MAX_LAG_S * speed.max(1.0) {
                origin = Some((tick, time, pace));
            }
            (((due - time) / driver.dt).floor().max(0.0) as usize).min(MAX_TICK_STEPS)
        };
        if steps > 0 {
            let d = driver.clone();
            let share = live.playing.load(Ordering::SeqCst).max(1) as u32;
            match blocking(move || d.advance(steps, TICK_WORK / share)).await {
                Ok(frames) => driver.publish(frames, MAX_EVENT_FRAMES),
                Err(e) => driver.fail(&e),
            }
        }
        tokio::time::sleep_until((tick + TICK).into()).await;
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
            links(("events" = (operation_id = "live_events",
                parameters(("env_id" = "$response.body#/env_id")),
                description = "The episode's frames as they happen")))),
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
        return Err(ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            "shutting_down",
            "the server is stopping",
        ));
    }
    let s = state.clone();
    let (driver, new) = blocking(move || {
        let (driver, new) = apply(&s, &env_id, &request)?;
        if new {
            set_pace(&driver, &request);
        }
        if let Some(steps) = request.steps {
            match driver.advance(steps as usize, Duration::MAX) {
                Ok(frames) => driver.publish(frames, MAX_STEPPED_FRAMES),
                Err(e) => {
                    driver.fail(&e);
                    return Err(e);
                }
            }
        }
        Ok((driver, new))
    })
    .await?;
    if new {
        if let Some(old) = state.live.remove(&driver.env_id) {
            drop(old);
        }
        lock(&state.live.drivers).insert(driver.env_id.clone(), driver.clone());
        tokio::spawn(drive(
            driver.clone(),
            state.store.clone(),
            state.live.clone(),
        ));
    }
    let status = if new {
        StatusCode::CREATED
    } else {
        StatusCode::OK
    };
    Ok((status, Json(driver.reply())))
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
    Ok(Json(driver(&state, &env_id)?.reply()))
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
        (status = 200, description = "The event stream", body = String, content_type = "text/event-stream"),
        TokenErrors,
        (status = 404, description = "Unknown env, or none live (`unknown_env`, `no_live_episode`)", body = ErrorReply),
    ))]
pub async fn live_events(
    State(state): State<AppState>,
    Path(EnvId { env_id }): Path<EnvId>,
) -> Result<Sse<impl futures_util::Stream<Item = Result<Event, std::convert::Infallible>>>, ApiError>
{
    let driver = driver(&state, &env_id)?;
    // Subscribed before the latest frame is read, so no step falls between the two.
    let receiver = driver.updates.subscribe();
    let first = vec![lock(&driver.episode).last.clone()];
    drop(driver);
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
