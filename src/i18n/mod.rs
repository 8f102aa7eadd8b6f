//! The window's and the lessons' words in English or German, through Fluent
//! (`assets/i18n/en.ftl`, `assets/i18n/de.ftl`), and numbers with the language's decimal mark.
//!
//! The language is the process's (set once by the binary: `--lang`, else the system locale)
//! unless a thread sets its own (a test, a worker writing a guide). The library's default is
//! English, so that the command line's outputs do not change with the machine's locale.

use std::cell::{Cell, RefCell};
use std::sync::atomic::{AtomicU8, Ordering};

use fluent_bundle::{FluentArgs, FluentBundle, FluentResource, FluentValue};

/// The English messages (every message ID has one).
pub const ENGLISH_FTL: &str = include_str!("../../assets/i18n/en.ftl");
/// The German messages (the same IDs and arguments as the English; a test checks it).
pub const GERMAN_FTL: &str = include_str!("../../assets/i18n/de.ftl");

/// A language of the window.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Language {
    /// English (decimal point).
    #[default]
    English,
    /// German (decimal comma), the school experiment's terms.
    German,
    /// English with every message doubled: shows where a longer language would be cut.
    Pseudo,
}

/// A language code that is not one of [`Language::CODES`].
#[derive(Debug, thiserror::Error)]
#[error("--lang: unknown language '{0}' (allowed: en, de, pseudo)")]
pub struct UnknownLanguage(pub String);

impl Language {
    /// The codes `--lang` takes.
    pub const CODES: [&'static str; 3] = ["en", "de", "pseudo"];

    /// The language of `code` ("en", "de", "pseudo"; a region such as "de-AT" is ignored).
    pub fn parse(code: &str) -> Result<Self, UnknownLanguage> {
        let lower = code.trim().to_ascii_lowercase();
        let base = lower.split(['-', '_', '.']).next().unwrap_or_default();
        match base {
            "en" => Ok(Self::English),
            "de" => Ok(Self::German),
            "pseudo" => Ok(Self::Pseudo),
            _ => Err(UnknownLanguage(code.to_string())),
        }
    }

    /// The system locale's language: the first of `LC_ALL`, `LC_MESSAGES`, `LANG` that is set
    /// (POSIX order); German for `de…`, else English.
    pub fn from_environment() -> Self {
        ["LC_ALL", "LC_MESSAGES", "LANG"]
            .iter()
            .find_map(|k| std::env::var(k).ok().filter(|v| !v.is_empty()))
            .and_then(|v| Self::parse(&v).ok())
            .filter(|l| *l != Self::Pseudo)
            .unwrap_or(Self::English)
    }

    /// Whether numbers are written with a decimal comma.
    pub fn decimal_comma(self) -> bool {
        self == Self::German
    }

    fn code(self) -> u8 {
        match self {
            Self::English => 0,
            Self::German => 1,
            Self::Pseudo => 2,
        }
    }

    fn from_code(code: u8) -> Self {
        match code {
            1 => Self::German,
            2 => Self::Pseudo,
            _ => Self::English,
        }
    }
}

static PROCESS_LANGUAGE: AtomicU8 = AtomicU8::new(0);

thread_local! {
    static THREAD_LANGUAGE: Cell<Option<Language>> = const { Cell::new(None) };
    static BUNDLES: RefCell<Vec<(Language, FluentBundle<FluentResource>)>> =
        const { RefCell::new(Vec::new()) };
}

/// Sets the language of the whole process (the binary, once, at its start).
pub fn set_process_language(language: Language) {
    PROCESS_LANGUAGE.store(language.code(), Ordering::Relaxed);
}

/// Sets the language of the calling thread only (None: the process's again).
pub fn set_thread_language(language: Option<Language>) {
    THREAD_LANGUAGE.with(|l| l.set(language));
}

/// The language texts are made in on this thread.
pub fn language() -> Language {
    THREAD_LANGUAGE
        .with(Cell::get)
        .unwrap_or_else(|| Language::from_code(PROCESS_LANGUAGE.load(Ordering::Relaxed)))
}

fn bundle_for(language: Language) -> FluentBundle<FluentResource> {
    let (text, tag) = match language {
        Language::German => (GERMAN_FTL, "de"),
        Language::English | Language::Pseudo => (ENGLISH_FTL, "en"),
    };
    let id: unic_langid::LanguageIdentifier = tag.parse().unwrap_or_default();
    let mut bundle = FluentBundle::new(vec![id]);
    // No Unicode isolation marks around arguments: egui would draw them as boxes.
    bundle.set_use_isolating(false);
    // The resources are compiled in and checked by tests: a parse error cannot reach a user.
    let resource = FluentResource::try_new(text.to_string()).unwrap_or_else(|(r, _)| r);
    let _ = bundle.add_resource(resource);
    bundle
}

fn format_in(language: Language, id: &str, args: Option<&FluentArgs<'_>>) -> Option<String> {
    BUNDLES.with(|b| {
        let mut bundles = b.borrow_mut();
        if !bundles.iter().any(|(l, _)| *l == language) {
            bundles.push((language, bundle_for(language)));
        }
        let (_, bundle) = bundles.iter().find(|(l, _)| *l == language)?;
        let pattern = bundle.get_message(id)?.value()?;
        let mut errors = Vec::new();
        Some(
            bundle
                .format_pattern(pattern, args, &mut errors)
                .into_owned(),
        )
    })
}

fn translate(id: &str, args: Option<&FluentArgs<'_>>) -> String {
    let language = language();
    let text = format_in(language, id, args)
        .or_else(|| format_in(Language::English, id, args))
        .unwrap_or_else(|| id.to_string());
    if language == Language::Pseudo {
        format!("{text} {text}")
    } else {
        text
    }
}

/// The message `id` in the current language (English if the language lacks it, the ID itself
/// if English does too).
pub fn tr(id: &str) -> String {
    translate(id, None)
}

/// The message `id` with its arguments (`$name` in the message), each already written out
/// (numbers through [`num`]).
pub fn tr_args(id: &str, args: &[(&str, String)]) -> String {
    let mut fluent = FluentArgs::new();
    for (name, value) in args {
        fluent.set(*name, FluentValue::from(value.clone()));
    }
    translate(id, Some(&fluent))
}

/// `text` (a number written with a decimal point) with the language's decimal mark.
pub fn decimal_mark(text: String) -> String {
    if language().decimal_comma() {
        text.replace('.', ",")
    } else {
        text
    }
}

/// `value` with `decimals` digits after the language's decimal mark ("0.571" or "0,571").
pub fn num(value: f64, decimals: usize) -> String {
    decimal_mark(format!("{value:.decimals$}"))
}

/// `value` in as few digits as it takes (like `{}`), with the language's decimal mark.
pub fn shortest(value: f64) -> String {
    decimal_mark(format!("{value}"))
}

/// `value` with a sign and `decimals` digits, like `{:+.2}`.
pub fn signed_num(value: f64, decimals: usize) -> String {
    decimal_mark(format!("{value:+.decimals$}"))
}

/// A number as typed in the current language: in German "0,5" (and "0.5"), in English "0.5".
pub fn parse_number(text: &str) -> Result<f64, std::num::ParseFloatError> {
    let t = text.trim();
    if language().decimal_comma() {
        t.replace(',', ".").parse()
    } else {
        t.parse()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_language_comes_from_its_code_and_numbers_take_its_decimal_mark() {
        assert_eq!(Language::parse("de_DE.UTF-8").ok(), Some(Language::German));
        assert_eq!(Language::parse("en-GB").ok(), Some(Language::English));
        assert!(Language::parse("fr").is_err());
        set_thread_language(Some(Language::German));
        assert_eq!(num(0.5714, 3), "0,571");
        assert_eq!(parse_number("0,25").ok(), Some(0.25));
        set_thread_language(Some(Language::English));
        assert_eq!(num(0.5714, 3), "0.571");
        assert!(parse_number("0,25").is_err());
        set_thread_language(None);
    }
}
