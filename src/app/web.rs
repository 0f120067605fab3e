//! The page's side of the browser app (wasm32 only): the options in the URL, the progress
//! marker the page and the browser test read, downloads and the file picker.
//!
//! - The URL takes the desktop's main options: `?team-size=11&speed=max&overlays=all`.
//! - Every frame the app writes these attributes on `<body>`: `data-aspl-frames`,
//!   `data-aspl-cycles` (decision cycles simulated by the current match: a rebuild from the
//!   panel or a loaded config starts it again at 0), `data-aspl-cps` (cycles per second over
//!   the last second), `data-aspl-sim-ms` (wall time spent simulating since the page
//!   loaded), `data-aspl-team-size` (blue's size; the panel sets both) and
//!   `data-aspl-message` (the panel's last message). The first frame also logs
//!   `aspl-soccer: first frame after N ms` to the console and sets
//!   `data-aspl-first-frame-ms`.
//! - What the URL got wrong is shown in the panel (and warned on the console).
//! - `?replay=URL` fetches a replay (relative to the page) and opens it;
//!   `data-aspl-replay` on `<body>` says `frame/frames cycle` while one is open, and
//!   `data-aspl-replay-digest` its [`crate::replay::Replay::digest`].
//! - The trained policies the match starts with are fetched from beside the page
//!   ([`crate::front::SITE_POLICIES`]) before the app starts; one that cannot be had leaves
//!   its team untrained, and the panel says why.
//! - `?config=URL&blue=URL&yellow=URL&seed=N` fetches a config and policies (`embedded`: the
//!   site's own trained policy of that side) and plays them live; with `game=N` it re-simulates game N
//!   of their frozen, greedy match instead (what `aspl-soccer eval --record all` records as
//!   `game-00000N.replay.gz`, bit for bit) and opens it as a replay; `data-aspl-rerun` says
//!   `played/N` meanwhile. See [`crate::front::Setup`].
//! - Files: "Download" offers the config (`aspl-soccer.ron`) or a policy
//!   (`blue.policy.json`, `yellow.policy.json`); "Open…" shows the browser's file picker
//!   (gzipped files are unpacked). The page's script reaches the same requests through the
//!   functions the module exports (`save`, `open`, `load`; see `src/main.rs`).

use std::cell::RefCell;

use bevy::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

use super::{AppOptions, AppSystems, FrameStats};
use crate::front::{Front, Setup, UiAction};
use crate::logic::pitch::Team;
use crate::logic::team::PerTeam;

/// A file the browser app can save or open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileKind {
    /// The running config, as RON.
    Config,
    /// A team's policy, as JSON (the format `train` writes).
    Policy(Team),
    /// A replay (`.replay.gz`): opened to watch; a recording downloads as one.
    Replay,
}

impl FileKind {
    /// Parses the page script's name for a file: `config`, `blue` or `yellow`.
    pub fn parse(s: &str) -> Result<FileKind, String> {
        match s {
            "config" => Ok(FileKind::Config),
            "blue" => Ok(FileKind::Policy(Team::Blue)),
            "yellow" => Ok(FileKind::Policy(Team::Yellow)),
            "replay" => Ok(FileKind::Replay),
            _ => Err(format!(
                "unknown file kind `{s}`: use config, blue, yellow or replay"
            )),
        }
    }

    /// The name a download gets.
    pub fn file_name(self) -> &'static str {
        match self {
            FileKind::Config => "aspl-soccer.ron",
            FileKind::Policy(team) => crate::files::policy_file_name(team),
            FileKind::Replay => crate::front::DEFAULT_REPLAY_PATH,
        }
    }

    fn accept(self) -> &'static str {
        match self {
            FileKind::Config => ".ron,.txt,.gz",
            FileKind::Policy(_) => ".json,.gz",
            FileKind::Replay => ".gz",
        }
    }
}

/// A request from the panel or the page's script, carried out by [`serve_requests`] on the
/// next frame (the exported functions cannot reach the world).
#[derive(Clone, Debug)]
pub enum Request {
    /// Download a file.
    Save(FileKind),
    /// Show the file picker for a file.
    Open(FileKind),
    /// Load a file's contents (from the picker or the page's script), with its name.
    Load(FileKind, String, Vec<u8>),
    /// Set up a match from a link's files ([`fetch_setup`]).
    SetUp(Setup),
    /// A picked file that could not be read.
    Failed(String),
}

thread_local! {
    static REQUESTS: RefCell<Vec<Request>> = const { RefCell::new(Vec::new()) };
}

/// Queues a request for the next frame.
pub fn request(r: Request) {
    REQUESTS.with(|q| q.borrow_mut().push(r));
}

/// Starts the app with the options in the page's URL, once the site's trained policies
/// have arrived (or failed to).
pub fn start() {
    let options = options_from_url();
    for p in &options.problems {
        web_sys::console::warn_1(&format!("aspl-soccer: {p}").into());
    }
    wasm_bindgen_futures::spawn_local(async move {
        let mut files = PerTeam::new(Err(String::new()), Err(String::new()));
        for team in Team::BOTH {
            files[team] = fetch_bytes(crate::front::SITE_POLICIES[team.index()]).await;
        }
        super::run(options, Front::with_trained_policies(files));
    });
}

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// The app's options from the URL's query (`team-size`, `speed`, `overlays=all`), and what
/// was wrong with it (those parameters are left at their defaults).
fn options_from_url() -> AppOptions {
    let search = window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    AppOptions::from_query(&search)
}

pub(super) fn plugin(app: &mut App) {
    app.add_systems(Update, serve_requests.in_set(AppSystems::Input));
    app.add_systems(Update, mark_progress.in_set(AppSystems::Record));
}

/// Carries out the queued requests.
fn serve_requests(mut front: NonSendMut<Front>) {
    // A finished recording downloads as a replay.
    if let Some(r) = front.recorded.take() {
        let name = FileKind::Replay.file_name();
        let n = r.frames.len();
        let done =
            download(name, &r.to_bytes()).map(|()| format!("downloaded {name} ({n} cycles)"));
        front.report(done);
    }
    let requests = REQUESTS.with(|q| std::mem::take(&mut *q.borrow_mut()));
    for r in requests {
        match r {
            Request::Save(FileKind::Replay) => {
                front.fail(
                    "record a game first (Record, or the R key): it downloads when it stops".into(),
                );
            }
            Request::Save(kind) => {
                let text = match kind {
                    FileKind::Config => Some(front.config().to_ron()),
                    FileKind::Policy(team) => front.policy_json(team),
                    FileKind::Replay => unreachable!("served above"),
                };
                let Some(text) = text else {
                    let FileKind::Policy(team) = kind else {
                        unreachable!("a config always has a text")
                    };
                    let kind = front.config().team(team).kind;
                    front.fail(format!(
                        "{} is {}, which has no policy to save",
                        team.name(),
                        kind.name()
                    ));
                    continue;
                };
                let name = kind.file_name();
                let r = download(name, text.as_bytes()).map(|()| format!("downloaded {name}"));
                front.report(r);
            }
            Request::Open(kind) => {
                if let Err(e) = open_picker(kind) {
                    front.fail(e);
                }
            }
            Request::Load(FileKind::Config, name, bytes) => {
                front.apply(UiAction::LoadConfigBytes(name, bytes));
            }
            Request::Load(FileKind::Policy(team), name, bytes) => {
                front.apply(UiAction::LoadPolicyBytes(team, name, bytes));
            }
            Request::Load(FileKind::Replay, name, bytes) => {
                front.apply(UiAction::OpenReplayBytes(name, bytes));
            }
            Request::SetUp(setup) => front.set_up(setup),
            Request::Failed(e) => front.fail(e),
        }
    }
}

fn js_error(what: &str, e: JsValue) -> String {
    let detail = e
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| e.as_string())
        .unwrap_or_else(|| format!("{e:?}"));
    format!("{what}: {detail}")
}

/// Offers `bytes` to the user as a download named `name`.
fn download(name: &str, bytes: &[u8]) -> Result<(), String> {
    let fail = |e| js_error(&format!("cannot download {name}"), e);
    let document = window()
        .and_then(|w| w.document())
        .ok_or("cannot download: no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type("application/octet-stream");
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let a: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| "cannot download: no anchor element".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    // The download has started from the object URL; let it go a moment later.
    let revoke = Closure::once_into_js(move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    if let Some(w) = window() {
        let _ =
            w.set_timeout_with_callback_and_timeout_and_arguments_0(revoke.unchecked_ref(), 10_000);
    }
    Ok(())
}

/// Shows the browser's file picker; the chosen file arrives as a [`Request::Load`].
fn open_picker(kind: FileKind) -> Result<(), String> {
    let fail = |e| js_error("cannot open the file picker", e);
    let document = window()
        .and_then(|w| w.document())
        .ok_or("cannot open the file picker: no document")?;
    let input: web_sys::HtmlInputElement = document
        .create_element("input")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| "cannot open the file picker: no input element".to_string())?;
    input.set_type("file");
    input.set_accept(kind.accept());
    let picked = input.clone();
    let on_change = Closure::once_into_js(move || {
        let Some(file) = picked.files().and_then(|f| f.get(0)) else {
            return;
        };
        let name = file.name();
        wasm_bindgen_futures::spawn_local(async move {
            let read = wasm_bindgen_futures::JsFuture::from(file.array_buffer()).await;
            request(match read {
                Ok(buffer) => Request::Load(kind, name, js_sys::Uint8Array::new(&buffer).to_vec()),
                Err(e) => Request::Failed(js_error(&format!("cannot read {name}"), e)),
            });
        });
    });
    input.set_onchange(Some(on_change.unchecked_ref()));
    input.click();
    Ok(())
}

/// The bytes at `url` (relative to the page).
async fn fetch_bytes(url: &str) -> Result<Vec<u8>, String> {
    let w = window().ok_or_else(|| "no window".to_string())?;
    let fail = |e| js_error(&format!("cannot fetch {url}"), e);
    let response = wasm_bindgen_futures::JsFuture::from(w.fetch_with_str(url))
        .await
        .map_err(fail)?;
    let response: web_sys::Response = response
        .dyn_into()
        .map_err(|_| format!("cannot fetch {url}: not a response"))?;
    if !response.ok() {
        return Err(format!("cannot fetch {url}: HTTP {}", response.status()));
    }
    let buffer = wasm_bindgen_futures::JsFuture::from(response.array_buffer().map_err(fail)?)
        .await
        .map_err(fail)?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}

/// Fetches the replay at `url` (relative to the page: `?replay=replays/demo.replay.gz`) and
/// opens it when it arrives; a failed fetch is a message in the panel.
pub fn fetch_replay(url: String) {
    wasm_bindgen_futures::spawn_local(async move {
        request(match fetch_bytes(&url).await {
            Ok(bytes) => Request::Load(FileKind::Replay, url.clone(), bytes),
            Err(e) => Request::Failed(e),
        });
    });
}

/// Fetches the files of a link to a match (`?config=URL&blue=URL&yellow=URL`; a policy URL
/// `embedded` is the app's own) and sets it up when they have all arrived; a failed fetch is
/// a message in the panel and changes nothing.
pub fn fetch_setup(link: super::UrlSetup) {
    wasm_bindgen_futures::spawn_local(async move {
        let got = async {
            let config = match &link.config {
                Some(url) => Some((url.clone(), fetch_bytes(url).await?)),
                None => None,
            };
            let mut policies = PerTeam::new(None, None);
            for team in Team::BOTH {
                let Some(url) = &link.policies[team] else {
                    continue;
                };
                // `embedded`: the site's own (the browser's cache has it since the start).
                let bytes = if url == "embedded" {
                    fetch_bytes(crate::front::SITE_POLICIES[team.index()]).await?
                } else {
                    fetch_bytes(url).await?
                };
                policies[team] = Some((url.clone(), bytes));
            }
            Ok::<_, String>(Setup {
                config,
                policies,
                team_size: link.team_size,
                seed: link.seed,
                game: link.game,
            })
        }
        .await;
        request(match got {
            Ok(setup) => Request::SetUp(setup),
            Err(e) => Request::Failed(e),
        });
    });
}

/// Writes the progress marker on `<body>` (see the module's documentation).
fn mark_progress(front: NonSend<Front>, stats: Res<FrameStats>, mut first: Local<bool>) {
    let Some(body) = window().and_then(|w| w.document()).and_then(|d| d.body()) else {
        return;
    };
    let config = front.config();
    let cycles = front.steps_total() / u64::from(config.steps_per_cycle.max(1));
    let set = |k: &str, v: String| {
        let _ = body.set_attribute(k, &v);
    };
    set("data-aspl-frames", stats.frames.to_string());
    set("data-aspl-cycles", cycles.to_string());
    set("data-aspl-cps", format!("{:.0}", stats.cycles_per_second));
    set(
        "data-aspl-sim-ms",
        format!("{:.1}", stats.sim_total * 1000.0),
    );
    set("data-aspl-team-size", config.blue.size.to_string());
    // A replay's cursor: `frame/frames cycle`, empty without a replay.
    set(
        "data-aspl-replay",
        front.replay.as_ref().map_or(String::new(), |p| {
            format!("{}/{} {}", p.cursor(), p.len(), p.frame().cycle)
        }),
    );
    // The open replay's digest of its play (`aspl-soccer replay FILE --info` prints a file's).
    set(
        "data-aspl-replay-digest",
        front
            .replay
            .as_ref()
            .map_or(String::new(), |p| p.digest.clone()),
    );
    // A re-simulation under way: `played/game`.
    set(
        "data-aspl-rerun",
        front
            .rerun_progress()
            .map_or(String::new(), |(played, game)| format!("{played}/{game}")),
    );
    set(
        "data-aspl-message",
        front
            .message
            .as_ref()
            .map_or(String::new(), |m| m.text.clone()),
    );
    if !*first {
        *first = true;
        let ms = window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now());
        set("data-aspl-first-frame-ms", format!("{ms:.0}"));
        info!("aspl-soccer: first frame after {ms:.0} ms");
    }
}
