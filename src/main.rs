//! `aspl-soccer`: on the desktop, the command line ([`cli`]); in the browser
//! (`wasm32-unknown-unknown` with the `web` feature, see `web/build.sh`), the app itself,
//! started by the page.

#[cfg(not(target_arch = "wasm32"))]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(all(target_arch = "wasm32", not(feature = "web")))]
compile_error!("the browser build needs the `web` feature: use web/build.sh");

#[cfg(all(target_arch = "wasm32", feature = "web"))]
fn main() {
    aspl_soccer::app::web::start();
}

/// What the page's script can ask of the app (`web/index.html` puts these on
/// `window.aspl`); each request is carried out on the next frame, like the panel's buttons.
/// `kind` is `config`, `blue` or `yellow`.
#[cfg(all(target_arch = "wasm32", feature = "web"))]
mod page_api {
    use aspl_soccer::app::web::{FileKind, Request, request};
    use wasm_bindgen::prelude::*;

    fn kind(s: &str) -> Result<FileKind, JsError> {
        FileKind::parse(s).map_err(|e| JsError::new(&e))
    }

    /// Downloads the running config or a team's policy.
    #[wasm_bindgen]
    pub fn save(kind_name: &str) -> Result<(), JsError> {
        request(Request::Save(kind(kind_name)?));
        Ok(())
    }

    /// Shows the file picker for the config or a team's policy.
    #[wasm_bindgen]
    pub fn open(kind_name: &str) -> Result<(), JsError> {
        request(Request::Open(kind(kind_name)?));
        Ok(())
    }

    /// Plays a short seeded match headless, in the page, and returns its fingerprint (JSON):
    /// the same as `aspl-soccer fingerprint --team-size N --games G --cycles C --seed S
    /// --every E` natively when both builds play the same bits.
    #[wasm_bindgen]
    pub fn fingerprint(
        team_size: usize,
        games: u32,
        cycles: u32,
        seed: u32,
        every: u32,
    ) -> Result<String, JsError> {
        use aspl_soccer::sim::{Fingerprint, FingerprintPlan};
        let plan = FingerprintPlan::new(team_size, games, cycles, u64::from(seed), every);
        let f = Fingerprint::of(&plan).map_err(|e| JsError::new(&e.to_string()))?;
        serde_json::to_string(&f).map_err(|e| JsError::new(&e.to_string()))
    }

    /// Loads a file's contents (text or gzip) as the config or a team's policy.
    #[wasm_bindgen]
    pub fn load(kind_name: &str, name: String, bytes: Vec<u8>) -> Result<(), JsError> {
        request(Request::Load(kind(kind_name)?, name, bytes));
        Ok(())
    }
}
