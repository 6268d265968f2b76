//! `symdyn-macros`: the `robot!()` and `pair!()` procedural macros.
//!
//! ```text
//! symdyn_macros::robot!("robots/puma560.yaml");
//! symdyn_macros::robot!(path = "robots/puma560.yaml", frames = optimal, params = runtime);
//! symdyn_macros::robot!(path = "robots/urdf/panda.urdf", tip = "panda_link8");
//! ```
//!
//! expands to the same `pub mod <robot> { ... }` that `symdyn::Builder` writes
//! for the same options. The path is relative to `CARGO_MANIFEST_DIR` (or, if
//! no file is there, to the file that calls the macro). The expansion includes
//! the robot file (YAML, or URDF for a name ending in `.urdf`) with `include_str!`, so editing it re-runs the macro. Errors are
//! `compile_error!`s at the path literal, with the YAML's line, column and
//! field in the message; the macros never panic (a panic inside symdyn would
//! be a bug, and is a `compile_error!` too). Generation's warnings (a frame
//! search cut short by its budget, for a long chain; a robot file that a pair
//! file names outside the crate) are compiler warnings at the path literal.
//! Options: `path` (a string), `frames` (`optimal`, `thesis`, `dh`, `craig`
//! or `as_written`; default `optimal`), `params`
//! (`folded` or `runtime`; default `folded`), `tip` (a string: the tip link
//! of a URDF file's chain; default the child link of its last movable joint,
//! where its movable joints form one chain), `fma` (`true` or `false`;
//! default `true` for `f64`: fused multiply-add under `cfg(target_feature =
//! "fma")`, the unfused code otherwise, as `Builder::fma`), `lanes` (`1` or `4`; default `1`: with 4, the
//! four-lane functions `inverse_dynamics_x4`, ... too, as `Builder::lanes`),
//! `trig_inputs` (`true` or `false`; default `false`: with `true`, the
//! functions taking the joint angles' sines and cosines,
//! `inverse_dynamics_trig(sin_q, cos_q, q, ...)`, ... too, and with `lanes
//! = 4` `inverse_dynamics_x4_trig`, ..., as `Builder::trig_inputs`), `scalar` (`f64` or `f32`; default `f64`: with
//! `f32`, single-precision code for microcontrollers, as `Builder::scalar`;
//! not with `lanes = 4` or `fma = true`).
//!
//! `pair!(path = "robots/pairs/planar2_task.yaml")` (or `pair!("...")`) expands
//! likewise to a master-slave pair's `pub mod <pair>` (as `Builder::compile_pairs`
//! writes it), tracking the pair file and every robot file it names; options
//! `params` as for `robot!()` (`runtime`: both arms' inertial parameters and
//! gravity as `master::Params` / `slave::Params` arguments of `control`) and
//! `fma` (default `true`: the controller and the arms' functions fused under
//! `cfg(target_feature = "fma")`; `false`: unfused alone).
//!
//! This crate only parses the arguments; the work is `symdyn::macro_support::expand`
//! (and `expand_pair`).

use proc_macro::TokenStream;
use proc_macro2::Span;
use quote::quote;
use syn::parse::{Parse, ParseStream};
use syn::{Ident, LitStr, Token};

use symdyn::macro_support::{MacroOptions, expand, expand_pair_with};
use symdyn::{FrameChoice, ParamMode, ScalarType};

struct Args {
    path: LitStr,
    params: ParamMode,
    frames: FrameChoice,
    tip: Option<LitStr>,
    fma: Option<bool>,
    lanes: usize,
    trig_inputs: bool,
    scalar: ScalarType,
}

impl Parse for Args {
    fn parse(input: ParseStream) -> syn::Result<Args> {
        if input.peek(LitStr) {
            let path: LitStr = input.parse()?;
            if !input.is_empty() {
                return Err(input.error("expected only the path, or `path = \"...\"` and options"));
            }
            return Ok(Args {
                path,
                params: ParamMode::Folded,
                frames: FrameChoice::Optimal,
                tip: None,
                fma: None,
                lanes: 1,
                trig_inputs: false,
                scalar: ScalarType::F64,
            });
        }
        let mut path = None;
        let mut tip = None;
        let mut params = ParamMode::Folded;
        let mut frames = FrameChoice::Optimal;
        let mut fma = None;
        let mut lanes = 1;
        let mut trig_inputs = false;
        let mut scalar = ScalarType::F64;
        while !input.is_empty() {
            let key: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            match key.to_string().as_str() {
                "path" => path = Some(input.parse::<LitStr>()?),
                "tip" => tip = Some(input.parse::<LitStr>()?),
                "params" => params = param_mode(&input.parse::<Ident>()?)?,
                "frames" => {
                    let v: Ident = input.parse()?;
                    frames = FrameChoice::from_name(&v.to_string()).ok_or_else(|| {
                        let names: Vec<&str> = FrameChoice::ALL.iter().map(|c| c.name()).collect();
                        syn::Error::new(
                            v.span(),
                            format!("unknown frames `{v}`; expected one of {}", names.join(", ")),
                        )
                    })?;
                }
                "fma" => fma = Some(input.parse::<syn::LitBool>()?.value),
                "trig_inputs" => trig_inputs = input.parse::<syn::LitBool>()?.value,
                "scalar" => {
                    let v: Ident = input.parse()?;
                    scalar = ScalarType::from_name(&v.to_string()).ok_or_else(|| {
                        syn::Error::new(
                            v.span(),
                            format!("unknown scalar `{v}`; expected {}", ScalarType::expected()),
                        )
                    })?;
                }
                "lanes" => {
                    let v: syn::LitInt = input.parse()?;
                    lanes = match v.base10_parse::<usize>() {
                        Ok(n @ (1 | 4)) => n,
                        _ => {
                            return Err(syn::Error::new(
                                v.span(),
                                format!("unknown lanes `{v}`; expected `1` or `4`"),
                            ));
                        }
                    };
                }
                other => {
                    return Err(syn::Error::new(
                        key.span(),
                        format!(
                            "unknown option `{other}`; expected `path`, `frames`, `params`, `tip`, `fma`, `lanes`, `trig_inputs`, `scalar`"
                        ),
                    ));
                }
            }
            if !input.is_empty() {
                input.parse::<Token![,]>()?;
            }
        }
        let path = path.ok_or_else(|| syn::Error::new(Span::call_site(), "missing `path = \"...\"`"))?;
        Ok(Args {
            path,
            params,
            frames,
            tip,
            fma,
            lanes,
            trig_inputs,
            scalar,
        })
    }
}

/// The `params` option's value: `folded` or `runtime`.
fn param_mode(v: &Ident) -> syn::Result<ParamMode> {
    match v.to_string().as_str() {
        "folded" => Ok(ParamMode::Folded),
        "runtime" => Ok(ParamMode::Runtime),
        other => Err(syn::Error::new(
            v.span(),
            format!("unknown params `{other}`; expected `folded` or `runtime`"),
        )),
    }
}

/// `pair!()`'s arguments: the path alone, or `path = "..."`, `params` and `fma`.
struct PairArgs {
    path: LitStr,
    params: ParamMode,
    fma: bool,
}

impl Parse for PairArgs {
    fn parse(input: ParseStream) -> syn::Result<PairArgs> {
        if input.peek(LitStr) {
            let path: LitStr = input.parse()?;
            if !input.is_empty() {
                return Err(input.error("expected only the path, or `path = \"...\"` and options"));
            }
            return Ok(PairArgs {
                path,
                params: ParamMode::Folded,
                fma: true,
            });
        }
        let mut path = None;
        let mut params = ParamMode::Folded;
        let mut fma = true;
        while !input.is_empty() {
            let key: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            match key.to_string().as_str() {
                "path" => path = Some(input.parse::<LitStr>()?),
                "params" => params = param_mode(&input.parse::<Ident>()?)?,
                "fma" => fma = input.parse::<syn::LitBool>()?.value,
                other => {
                    return Err(syn::Error::new(
                        key.span(),
                        format!("unknown option `{other}`; expected `path`, `params`, `fma`"),
                    ));
                }
            }
            if !input.is_empty() {
                input.parse::<Token![,]>()?;
            }
        }
        let path = path.ok_or_else(|| syn::Error::new(Span::call_site(), "missing `path = \"...\"`"))?;
        Ok(PairArgs { path, params, fma })
    }
}

/// `CARGO_MANIFEST_DIR`, and the directory of the file holding `path`.
fn directories(path: &LitStr) -> (std::path::PathBuf, Option<std::path::PathBuf>) {
    let manifest_dir = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_default();
    let calling_dir = path
        .span()
        .unwrap()
        .local_file()
        .and_then(|f| f.parent().map(|p| p.to_path_buf()));
    (manifest_dir, calling_dir)
}

/// The expansion of a macro call: `expand`'s, or its panic (a bug in
/// symdyn, never expected) as an error, so that the macro itself never
/// panics: every failure is a `compile_error!` at the path literal.
fn guarded<T>(path: &LitStr, expand: impl FnOnce() -> Result<T, symdyn::Error>) -> Result<T, proc_macro2::TokenStream> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(expand)) {
        Ok(Ok(expansion)) => Ok(expansion),
        Ok(Err(error)) => Err(syn::Error::new(path.span(), error.to_string()).to_compile_error()),
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            let message = format!("symdyn failed while generating from this file (a bug: please report it): {what}");
            Err(syn::Error::new(path.span(), message).to_compile_error())
        }
    }
}

/// Each warning as a compiler warning at the path literal (a use of a
/// deprecated item whose note is the warning: stable Rust has no other way
/// for a macro to warn).
fn warnings(path: &LitStr, warnings: &[String]) -> proc_macro2::TokenStream {
    let span = path.span();
    warnings
        .iter()
        .map(|w| {
            let note = format!("symdyn: {w}");
            quote::quote_spanned! {span=>
                const _: () = {
                    #[deprecated(note = #note)]
                    #[allow(non_camel_case_types)]
                    struct symdyn_warning;
                    let _ = symdyn_warning;
                };
            }
        })
        .collect()
}

/// The generated text as tokens, or a `compile_error!` at the path literal.
fn tokens(path: &LitStr, source: &str) -> Result<proc_macro2::TokenStream, proc_macro2::TokenStream> {
    source
        .parse()
        .map_err(|e: proc_macro2::LexError| syn::Error::new(path.span(), e.to_string()).to_compile_error())
}

/// Generates a robot's module from its YAML description at compile time.
#[proc_macro]
pub fn robot(input: TokenStream) -> TokenStream {
    let args = syn::parse_macro_input!(input as Args);
    let options = MacroOptions {
        path: args.path.value(),
        params: args.params,
        frames: args.frames,
        tip: args.tip.as_ref().map(LitStr::value),
        fma: args.fma,
        lanes: args.lanes,
        trig_inputs: args.trig_inputs,
        scalar: args.scalar,
    };
    let expanded = guarded(&args.path, || {
        let (manifest_dir, calling_dir) = directories(&args.path);
        expand(&options, &manifest_dir, calling_dir.as_deref())
    })
    .and_then(|e| {
        let module = tokens(&args.path, &e.source)?;
        let tracked = e.file.display().to_string();
        let warnings = warnings(&args.path, &e.warnings);
        Ok(quote! {
            const _: &str = include_str!(#tracked);
            #warnings
            #module
        })
    });
    expanded.unwrap_or_else(|error| error).into()
}

/// Generates a master-slave pair's module (`control`, `master`, `slave`, ...)
/// from its pair file at compile time; every file the pair reads is tracked.
#[proc_macro]
pub fn pair(input: TokenStream) -> TokenStream {
    let args = syn::parse_macro_input!(input as PairArgs);
    let path = args.path.value();
    let expanded = guarded(&args.path, || {
        let (manifest_dir, calling_dir) = directories(&args.path);
        expand_pair_with(&path, args.params, args.fma, &manifest_dir, calling_dir.as_deref())
    })
    .and_then(|e| {
        let module = tokens(&args.path, &e.source)?;
        let tracked = e.files.iter().map(|f| f.display().to_string());
        let warnings = warnings(&args.path, &e.warnings);
        Ok(quote! {
            #(const _: &str = include_str!(#tracked);)*
            #warnings
            #module
        })
    });
    expanded.unwrap_or_else(|error| error).into()
}
