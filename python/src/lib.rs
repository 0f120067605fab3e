//! `aspl_soccer._core`: the Rust side of the Python API. One class, [`Batch`]: many matches
//! of one [`EnvOptions`], stepped a decision cycle at a time on worker threads with the GIL
//! released, with numpy arrays in and out. The Gymnasium, PettingZoo and vector classes of
//! the `aspl_soccer` package are thin Python around it; every check of an option or an
//! action is made here and raised as `ValueError` naming the problem.

use aspl_soccer::env::{
    self, Actions, Autoreset, BatchOut, EVENT_NAMES, EnvOptions, LEVEL_NAMES, ObsMode, StepOut,
};
use aspl_soccer::raster::Canvas;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

fn value_error(e: String) -> PyErr {
    PyValueError::new_err(e)
}

/// Many matches of one environment, stepped together (`aspl_soccer.VecEnv` and, with one
/// match, the Gymnasium and PettingZoo environments).
#[pyclass(module = "aspl_soccer._core")]
struct Batch {
    inner: env::Batch,
    canvas: Option<Canvas>,
}

#[pymethods]
impl Batch {
    /// One match per seed in `seeds`, stepped on up to `threads` threads.
    #[new]
    #[pyo3(signature = (
        seeds, *, threads=1, team_size=5, control="blue", agents=None, teammates="aspl",
        opponent="aspl", action_space="aspl", observation="features", episode="trial",
        config=None, game_cycles=None, learn=false, autoreset="next_step"
    ))]
    fn new(
        seeds: Vec<u64>,
        threads: usize,
        team_size: usize,
        control: &str,
        agents: Option<usize>,
        teammates: &str,
        opponent: &str,
        action_space: &str,
        observation: &str,
        episode: &str,
        config: Option<std::path::PathBuf>,
        game_cycles: Option<u32>,
        learn: bool,
        autoreset: &str,
    ) -> PyResult<Batch> {
        if threads == 0 {
            return Err(value_error("threads = 0: at least 1".into()));
        }
        let spec = EnvOptions {
            team_size,
            control: control.into(),
            agents,
            teammates: teammates.into(),
            opponent: opponent.into(),
            action_space: action_space.into(),
            observation: observation.into(),
            episode: episode.into(),
            config,
            game_cycles,
            learn,
        }
        .build()
        .map_err(value_error)?;
        let autoreset: Autoreset = autoreset
            .parse()
            .map_err(|e| value_error(format!("autoreset: {e}")))?;
        let inner = env::Batch::new(spec, &seeds, threads, autoreset).map_err(value_error)?;
        Ok(Batch {
            inner,
            canvas: None,
        })
    }

    /// Matches in the batch.
    #[getter]
    fn num_envs(&self) -> usize {
        self.inner.len()
    }

    /// Controlled robots per match.
    #[getter]
    fn agents(&self) -> usize {
        self.inner.spec().agents
    }

    /// `blue_0`, `blue_1`, …: the controlled robots (shirt number − 1).
    #[getter]
    fn agent_names(&self) -> Vec<String> {
        self.inner.spec().agent_names()
    }

    /// Robots a side.
    #[getter]
    fn team_size(&self) -> usize {
        self.inner.spec().config.blue.size
    }

    /// `blue` or `yellow`.
    #[getter]
    fn control(&self) -> &'static str {
        self.inner.spec().control.name()
    }

    /// The action space's name.
    #[getter]
    fn action_space(&self) -> &'static str {
        self.inner.spec().action_space.name()
    }

    /// The bounds of a discrete action space (`MultiDiscrete` / `Discrete`), empty for `raw`.
    #[getter]
    fn action_nvec(&self) -> Vec<i64> {
        self.inner.spec().action_space.nvec().to_vec()
    }

    /// Numbers per agent and action.
    #[getter]
    fn action_width(&self) -> usize {
        self.inner.spec().action_space.width()
    }

    /// `features` or `state_index`.
    #[getter]
    fn observation(&self) -> &'static str {
        self.inner.spec().observation.name()
    }

    /// `trial` or `game`.
    #[getter]
    fn episode(&self) -> &'static str {
        self.inner.spec().episode.name()
    }

    /// The names of a `features` observation's numbers.
    #[getter]
    fn feature_names(&self) -> Vec<String> {
        self.inner.spec().feature_names()
    }

    /// The table rows a `state_index` observation ranges over.
    #[getter]
    fn state_count(&self) -> usize {
        self.inner.spec().state_count()
    }

    /// The names of the global state's numbers.
    #[getter]
    fn state_names(&self) -> Vec<String> {
        self.inner.spec().state_names()
    }

    /// The names of a step's events, in order.
    #[getter]
    fn event_names(&self) -> Vec<&'static str> {
        EVENT_NAMES.to_vec()
    }

    /// The levels' names, in index order.
    #[getter]
    fn level_names(&self) -> Vec<&'static str> {
        LEVEL_NAMES.to_vec()
    }

    /// Decision cycles per game.
    #[getter]
    fn cycles_per_game(&self) -> u32 {
        self.inner.spec().config.cycles_per_game
    }

    /// Simulated seconds per decision cycle (one step).
    #[getter]
    fn cycle_seconds(&self) -> f32 {
        let c = &self.inner.spec().config;
        c.steps_per_cycle as f32 * c.dt()
    }

    /// The full config of the matches, as RON.
    #[getter]
    fn config_ron(&self) -> String {
        self.inner.spec().config.to_ron()
    }

    /// Starts a new episode in every match: with `seeds`, new matches on them.
    #[pyo3(signature = (seeds=None))]
    fn reset(&mut self, seeds: Option<Vec<u64>>) -> PyResult<()> {
        self.inner.reset(seeds.as_deref()).map_err(value_error)
    }

    /// Starts a new episode in match `i` (with `seed`: a new match on it).
    #[pyo3(signature = (i, seed=None))]
    fn reset_one(&mut self, i: usize, seed: Option<u64>) -> PyResult<()> {
        self.check(i)?;
        self.inner
            .with_env(i, |e| e.reset(seed))
            .map_err(value_error)
    }

    /// The agents' observations: float32 (envs, agents, features) or int64 (envs, agents)
    /// table rows.
    fn obs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let spec = self.inner.spec();
        let (n, agents) = (self.inner.len(), spec.agents);
        Ok(match spec.observation {
            ObsMode::Features => {
                let w = spec.obs_width();
                let mut out = vec![0.0f32; n * agents * w];
                self.inner.each_env(|i, env| {
                    env.write_features(&mut out[i * agents * w..(i + 1) * agents * w]);
                });
                let a = Array3::from_shape_vec((n, agents, w), out).expect("the shape");
                a.into_pyarray(py).into_any()
            }
            ObsMode::StateIndex => {
                let mut out = vec![0i64; n * agents];
                self.inner.each_env(|i, env| {
                    env.write_state_index(&mut out[i * agents..(i + 1) * agents]);
                });
                let a = Array2::from_shape_vec((n, agents), out).expect("the shape");
                a.into_pyarray(py).into_any()
            }
        })
    }

    /// The level the rule ε gives each agent now: int64 (envs, agents).
    fn levels<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        let agents = self.inner.spec().agents;
        let mut out = Vec::with_capacity(self.inner.len() * agents);
        self.inner
            .each_env(|_, e| out.extend(e.levels().map(|l| l.index() as i64)));
        Array2::from_shape_vec((self.inner.len(), agents), out)
            .expect("the shape")
            .into_pyarray(py)
            .into_any()
    }

    /// The global state of match `i` (float32, `state_names`).
    fn state<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyAny>> {
        self.check(i)?;
        let mut out = vec![0.0f32; self.inner.spec().state_names().len()];
        self.inner.with_env(i, |e| e.write_state(&mut out));
        Ok(out.into_pyarray(py).into_any())
    }

    /// The score of match `i`'s current game: (blue, yellow), and the game's index and
    /// cycle.
    fn clock(&mut self, i: usize) -> PyResult<(u32, u32, u32, u32)> {
        self.check(i)?;
        let c = self.inner.with_env(i, |e| e.session().clock());
        Ok((c.score.0[0], c.score.0[1], c.game, c.cycle))
    }

    /// Plays one decision cycle in every match. `actions`: int64 (envs, agents, width) for
    /// the discrete spaces, float32 for `raw`. Returns the next observations (as `obs()`),
    /// rewards (float32, envs), terminated and truncated (bool, envs), events (int64, envs ×
    /// `event_names`), resets (bool: the step was an automatic reset), the agents' levels
    /// (as `levels()`) and, with `same_step` autoreset, the final features of the matches
    /// that ended (NaN for the others; else `None`). The matches step, and write what they
    /// return, on the worker threads with the GIL released.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let n = self.inner.len();
        let spec = self.inner.spec();
        let want = [n, spec.agents, spec.action_space.width()];
        let features = spec.observation == ObsMode::Features;
        let (agents, obs_width) = (spec.agents, spec.obs_width());
        let same_step = features && self.same_step();
        let mut steps = vec![StepOut::default(); n];
        let mut feats = vec![0.0f32; if features { n * agents * obs_width } else { 0 }];
        let mut rows = vec![0i64; if features { 0 } else { n * agents }];
        let mut levels = vec![0i64; n * agents];
        let mut finals = vec![f32::NAN; if same_step { n * agents * obs_width } else { 0 }];
        let acts = read_actions(actions, want)?;
        let out = BatchOut {
            steps: &mut steps,
            features: features.then_some(&mut feats[..]),
            rows: (!features).then_some(&mut rows[..]),
            levels: Some(&mut levels),
            final_features: same_step.then_some(&mut finals[..]),
        };
        let inner = &mut self.inner;
        py.detach(|| inner.step(acts.view(), out))
            .map_err(value_error)?;
        let obs = if features {
            Array3::from_shape_vec((n, agents, obs_width), feats)
                .expect("the shape")
                .into_pyarray(py)
                .into_any()
        } else {
            Array2::from_shape_vec((n, agents), rows)
                .expect("the shape")
                .into_pyarray(py)
                .into_any()
        };
        let rewards: Vec<f32> = steps.iter().map(|o| o.reward).collect();
        let terminated: Vec<bool> = steps.iter().map(|o| o.terminated).collect();
        let truncated: Vec<bool> = steps.iter().map(|o| o.truncated).collect();
        let resets: Vec<bool> = steps.iter().map(|o| o.reset).collect();
        let events: Vec<i64> = steps.iter().flat_map(|o| o.events.map(i64::from)).collect();
        let events = Array2::from_shape_vec((n, EVENT_NAMES.len()), events).expect("the shape");
        let levels = Array2::from_shape_vec((n, agents), levels).expect("the shape");
        let finals = if same_step {
            Array3::from_shape_vec((n, agents, obs_width), finals)
                .expect("the shape")
                .into_pyarray(py)
                .into_any()
        } else {
            py.None().into_bound(py)
        };
        PyTuple::new(
            py,
            [
                obs,
                rewards.into_pyarray(py).into_any(),
                terminated.into_pyarray(py).into_any(),
                truncated.into_pyarray(py).into_any(),
                events.into_pyarray(py).into_any(),
                resets.into_pyarray(py).into_any(),
                levels.into_pyarray(py).into_any(),
                finals,
            ],
        )
    }

    /// Plays `count` steps with the same `actions` (as for `step`) at every step, in Rust
    /// alone with the GIL released: the native reference of `python -m aspl_soccer.bench`.
    fn step_repeat(
        &mut self,
        py: Python<'_>,
        actions: &Bound<'_, PyAny>,
        count: usize,
    ) -> PyResult<()> {
        let n = self.inner.len();
        let spec = self.inner.spec();
        let acts = read_actions(actions, [n, spec.agents, spec.action_space.width()])?;
        // The same outputs as `step` writes, so the comparison is like with like.
        let features = spec.observation == ObsMode::Features;
        let mut feats = vec![
            0.0f32;
            if features {
                n * spec.agents * spec.obs_width()
            } else {
                0
            }
        ];
        let mut rows = vec![0i64; if features { 0 } else { n * spec.agents }];
        let mut levels = vec![0i64; n * spec.agents];
        let mut steps = vec![StepOut::default(); n];
        let inner = &mut self.inner;
        let run = || {
            (0..count).try_for_each(|_| {
                let out = BatchOut {
                    steps: &mut steps,
                    features: features.then_some(&mut feats[..]),
                    rows: (!features).then_some(&mut rows[..]),
                    levels: Some(&mut levels),
                    final_features: None,
                };
                inner.step(acts.view(), out)
            })
        };
        py.detach(run).map_err(value_error)
    }

    /// A picture of match `i`: uint8 (height, width, 3), drawn on the CPU.
    fn render<'py>(
        &mut self,
        py: Python<'py>,
        i: usize,
        width: u32,
        height: u32,
    ) -> PyResult<Bound<'py, PyAny>> {
        self.check(i)?;
        if self
            .canvas
            .as_ref()
            .is_none_or(|c| c.width() != width || c.height() != height)
        {
            self.canvas = Some(Canvas::new(width, height).map_err(|e| value_error(e.to_string()))?);
        }
        let canvas = self.canvas.as_mut().expect("made above");
        self.inner.with_env(i, |e| e.draw(canvas));
        let rgb = canvas.rgb();
        Ok(
            Array3::from_shape_vec((height as usize, width as usize, 3), rgb)
                .expect("the shape")
                .into_pyarray(py)
                .into_any(),
        )
    }
}

/// A step's actions, read from a numpy array of the shape `want`.
enum OwnedActions {
    Ints(Vec<i64>),
    Floats(Vec<f32>),
}

impl OwnedActions {
    fn view(&self) -> Actions<'_> {
        match self {
            OwnedActions::Ints(a) => Actions::Discrete(a),
            OwnedActions::Floats(a) => Actions::Continuous(a),
        }
    }
}

/// Reads `actions`: int64 (the discrete spaces) or float32 (`raw`), of shape `want`
/// (envs, agents, numbers per action).
fn read_actions(actions: &Bound<'_, PyAny>, want: [usize; 3]) -> PyResult<OwnedActions> {
    fn read<T: numpy::Element + Copy>(
        a: &Bound<'_, PyArrayDyn<T>>,
        want: [usize; 3],
    ) -> PyResult<Vec<T>> {
        let a: PyReadonlyArrayDyn<T> = a.readonly();
        if a.shape() != want {
            return Err(value_error(format!(
                "actions have shape {:?}; expected {want:?} (envs, agents, numbers per action)",
                a.shape()
            )));
        }
        Ok(a.as_slice()
            .map_err(|e| value_error(e.to_string()))?
            .to_vec())
    }
    if let Ok(a) = actions.cast::<PyArrayDyn<i64>>() {
        Ok(OwnedActions::Ints(read(a, want)?))
    } else if let Ok(a) = actions.cast::<PyArrayDyn<f32>>() {
        Ok(OwnedActions::Floats(read(a, want)?))
    } else {
        Err(value_error(
            "actions must be a numpy array of int64 (discrete spaces) or float32 (raw)".into(),
        ))
    }
}

impl Batch {
    fn check(&self, i: usize) -> PyResult<()> {
        let n = self.inner.len();
        if i >= n {
            return Err(PyIndexError::new_err(format!(
                "match {i} of a batch of {n}"
            )));
        }
        Ok(())
    }

    fn same_step(&self) -> bool {
        self.inner.autoreset() == Autoreset::SameStep
    }
}

/// The Rust core of `aspl_soccer`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Batch>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    let spaces: Vec<&str> = env::ActionSpace::ALL.iter().map(|a| a.name()).collect();
    m.add("ACTION_SPACES", spaces)?;
    m.add("OBSERVATIONS", vec!["features", "state_index"])?;
    m.add("EPISODES", vec!["trial", "game"])?;
    m.add("KINDS", vec!["aspl", "q", "scripted", "random"])?;
    Ok(())
}
