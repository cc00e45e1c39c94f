//! Finding rules: by name, by degree, and the table of every built-in rule.
//!
//! Names are `family:parameter[:option…][:modifier…]`:
//!
//! | name | rule |
//! |---|---|
//! | `lebedev:17` | Lebedev–Laikov rule of degree 17 (built-in, $S^2$) |
//! | `bazant-oh:21`, `icosahedral:61`, … | microplane rules (built-in, $S^2$) |
//! | `circle:64` | 64 equally spaced points on $S^1$ |
//! | `fibonacci:500` | spherical Fibonacci set of 500 points ($S^2$) |
//! | `montecarlo:1000:seed=7` | 1000 i.i.d. uniform points, seed 7 (seed 0 if omitted) |
//! | `montecarlo:1000:seed=7:antithetic` | 500 i.i.d. points and their opposites (N even; each option at most once) |
//!
//! and any name may end in modifiers, applied left to right: `:directions`
//! (the antipodal half, [`Rule::directions`]) and `:rotated=S` (a uniformly
//! random rotation from seed `S`, [`Rule::randomly_rotated`]).
//!
//! Built-in rules are expanded once, on first use, and served as
//! [`Cow::Borrowed`] without allocation; generated rules are [`Cow::Owned`].
//! Lookups by name and by degree return the same kind of value.

use std::borrow::Cow;
use std::sync::OnceLock;

use serde::Serialize;

use crate::circle::equally_spaced;
use crate::error::QuadratureError;
use crate::rule::Rule;
use crate::{fibonacci, lebedev, random};

/// Largest number of points a generated rule (`montecarlo`, `fibonacci`,
/// `circle`) may have.
pub const MAX_POINTS: usize = 10_000_000;

/// Numbers of points of the built-in equally spaced circle rules (`circle:N`
/// is generated for any other $N$ too).
pub const CIRCLE_BUILTIN: [usize; 10] = [4, 6, 8, 10, 12, 16, 24, 32, 48, 64];

const MONTECARLO_FORM: &str = "montecarlo:N[:seed=S][:antithetic] with 1 <= N <= 10000000";

/// One row of the registry table: a rule's metadata and derived numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RuleInfo {
    /// Family, e.g. `"lebedev"`.
    pub family: &'static str,
    /// Name accepted by the lookup, e.g. `"lebedev:17"`.
    pub name: String,
    /// Number of points.
    pub points: usize,
    /// Number of antipodal directions ($\pm\mathbf n$ pairs), if antipodal.
    pub directions: Option<usize>,
    /// Certified degree of exactness (`None`: exact for constants only).
    pub degree: Option<u32>,
    /// Whether every weight is positive.
    pub positive: bool,
    /// The smallest weight.
    pub min_weight: f64,
    /// Published source of the numbers.
    pub provenance: &'static str,
}

impl<const D: usize> Rule<D> {
    /// The rule's row of the registry table.
    pub fn info(&self) -> RuleInfo {
        let meta = self.meta();
        RuleInfo {
            family: meta.family,
            name: meta.name.clone(),
            points: self.len(),
            directions: self.directions().ok().map(Rule::len),
            degree: meta.degree,
            positive: self.is_positive(),
            min_weight: self.min_weight(),
            provenance: meta.provenance,
        }
    }
}

/// Every built-in rule on the sphere $S^2$: the 32 Lebedev–Laikov rules by
/// increasing degree, then the microplane rules.
pub fn sphere_rules() -> &'static [Rule<3>] {
    static RULES: OnceLock<Vec<Rule<3>>> = OnceLock::new();
    RULES.get_or_init(|| {
        let mut rules = lebedev::rules();
        rules.extend(crate::microplane::all());
        rules
    })
}

/// Every built-in rule on the circle $S^1$: `circle:N` for `N` in
/// [`CIRCLE_BUILTIN`].
pub fn circle_rules() -> &'static [Rule<2>] {
    static RULES: OnceLock<Vec<Rule<2>>> = OnceLock::new();
    RULES.get_or_init(|| CIRCLE_BUILTIN.iter().map(|&n| equally_spaced(n)).collect())
}

/// The registry table of [`sphere_rules`].
pub fn sphere_table() -> Vec<RuleInfo> {
    sphere_rules().iter().map(Rule::info).collect()
}

/// The registry table of [`circle_rules`].
pub fn circle_table() -> Vec<RuleInfo> {
    circle_rules().iter().map(Rule::info).collect()
}

/// The rule on $S^2$ with this name (see the [module docs](self) for the forms).
///
/// # Errors
/// [`QuadratureError::UnknownFamily`] (listing the families) or
/// [`QuadratureError::BadName`] (naming the bad part and the allowed values).
pub fn sphere(name: &str) -> Result<Cow<'static, Rule<3>>, QuadratureError> {
    lookup(name, sphere_rules(), &|family, args| match family {
        "fibonacci" => Ok(Some(fibonacci::fibonacci(count(
            name,
            args,
            "fibonacci:N",
        )?))),
        "montecarlo" => montecarlo(name, args).map(Some),
        _ => Ok(None),
    })
}

/// The rule on $S^1$ with this name: `circle:N`, `montecarlo:N[:seed=S][:antithetic]`,
/// and the modifiers of the [module docs](self).
///
/// # Errors
/// As [`sphere`].
pub fn circle(name: &str) -> Result<Cow<'static, Rule<2>>, QuadratureError> {
    lookup(name, circle_rules(), &|family, args| match family {
        "circle" => Ok(Some(equally_spaced(count(name, args, "circle:N")?))),
        "montecarlo" => montecarlo(name, args).map(Some),
        _ => Ok(None),
    })
}

/// The built-in rule on $S^2$ with the fewest points among those with all
/// weights positive and certified degree $\ge p$ (so never one of the Lebedev
/// rules with negative weights).
///
/// # Errors
/// [`QuadratureError::DegreeTooHigh`] beyond the highest certified degree.
pub fn sphere_by_degree(p: u32) -> Result<Cow<'static, Rule<3>>, QuadratureError> {
    by_degree(sphere_rules(), p, 2).map(Cow::Borrowed)
}

/// The equally spaced circle rule with the fewest points and degree $\ge p$:
/// `circle:(p+1)`.
///
/// # Errors
/// [`QuadratureError::DegreeTooHigh`] if it would exceed [`MAX_POINTS`].
pub fn circle_by_degree(p: u32) -> Result<Cow<'static, Rule<2>>, QuadratureError> {
    let n = p as usize + 1;
    if n > MAX_POINTS {
        return Err(QuadratureError::DegreeTooHigh {
            degree: p,
            sphere: 1,
            max: (MAX_POINTS - 1) as u32,
        });
    }
    circle(&format!("circle:{n}"))
}

fn by_degree<const D: usize>(
    rules: &'static [Rule<D>],
    p: u32,
    sphere: usize,
) -> Result<&'static Rule<D>, QuadratureError> {
    let eligible = || rules.iter().filter(|r| r.is_positive());
    eligible()
        .filter(|r| r.meta().degree.is_some_and(|d| d >= p))
        .min_by_key(|r| r.len())
        .ok_or(QuadratureError::DegreeTooHigh {
            degree: p,
            sphere,
            max: eligible()
                .filter_map(|r| r.meta().degree)
                .max()
                .unwrap_or(0),
        })
}

/// A family that generates rules from its name's parameters: `Ok(None)` if the
/// family is not one of them.
type Generate<'a, const D: usize> =
    dyn Fn(&str, &[&str]) -> Result<Option<Rule<D>>, QuadratureError> + 'a;

fn lookup<const D: usize>(
    name: &str,
    builtins: &'static [Rule<D>],
    generate: &Generate<'_, D>,
) -> Result<Cow<'static, Rule<D>>, QuadratureError> {
    if let Some(rule) = builtins.iter().find(|r| r.meta().name == name) {
        return Ok(Cow::Borrowed(rule));
    }
    if let Some(base) = name.strip_suffix(":directions") {
        return match lookup(base, builtins, generate)? {
            Cow::Borrowed(rule) => rule.directions().map(Cow::Borrowed),
            Cow::Owned(rule) => rule.directions().map(|d| Cow::Owned(d.clone())),
        };
    }
    if let Some((base, seed)) = name.rsplit_once(":rotated=") {
        let seed = parse_seed(name, seed, "NAME:rotated=S")?;
        return Ok(Cow::Owned(
            lookup(base, builtins, generate)?.randomly_rotated(seed),
        ));
    }
    let mut parts = name.split(':');
    let family = parts.next().unwrap_or_default();
    let args: Vec<&str> = parts.collect();
    if let Some(rule) = generate(family, &args)? {
        return Ok(Cow::Owned(rule));
    }
    let members: Vec<&str> = builtins
        .iter()
        .filter(|r| r.meta().family == family)
        .map(|r| r.meta().name.as_str())
        .collect();
    if !members.is_empty() {
        return Err(QuadratureError::BadName {
            name: name.to_owned(),
            reason: format!("the {family} rules are {}", members.join(", ")),
            form: match family {
                "lebedev" => "lebedev:DEGREE",
                _ => "family:DIRECTIONS[:variant], one of the names listed",
            },
        });
    }
    Err(unknown_family(name, family, builtins, D - 1))
}

fn unknown_family<const D: usize>(
    name: &str,
    family: &str,
    builtins: &[Rule<D>],
    sphere: usize,
) -> QuadratureError {
    let mut valid: Vec<String> = Vec::new();
    let mut families: Vec<&str> = builtins.iter().map(|r| r.meta().family).collect();
    families.dedup();
    for f in families.into_iter().filter(|&f| f != "circle") {
        let names: Vec<&str> = builtins
            .iter()
            .filter(|r| r.meta().family == f)
            .map(|r| r.meta().name.as_str())
            .collect();
        valid.push(format!("{f} ({})", summary(&names)));
    }
    if sphere == 1 {
        valid.push("circle (circle:N)".to_owned());
    } else {
        valid.push("fibonacci (fibonacci:N)".to_owned());
    }
    valid.push(format!("montecarlo ({MONTECARLO_FORM})"));
    QuadratureError::UnknownFamily {
        name: name.to_owned(),
        family: family.to_owned(),
        sphere,
        valid: valid.join(", "),
        example: if sphere == 1 {
            "circle:64"
        } else {
            "lebedev:17"
        },
    }
}

/// The names, abbreviated to the first two and the last when there are many.
fn summary(names: &[&str]) -> String {
    match names {
        [a, b, .., z] if names.len() > 5 => format!("{a}, {b}, …, {z} ({} rules)", names.len()),
        _ => names.join(", "),
    }
}

/// The single parameter `N` of `fibonacci:N` / `circle:N`.
fn count(name: &str, args: &[&str], form: &'static str) -> Result<usize, QuadratureError> {
    match args {
        [n] => parse_count(name, n, form),
        _ => Err(bad(
            name,
            format!("expected one parameter, got {}", args.len()),
            form,
        )),
    }
}

fn parse_count(name: &str, n: &str, form: &'static str) -> Result<usize, QuadratureError> {
    match n.parse::<usize>() {
        Ok(n) if (1..=MAX_POINTS).contains(&n) => Ok(n),
        _ => Err(count_error(name, n, form)),
    }
}

fn count_error(name: &str, n: &str, form: &'static str) -> QuadratureError {
    bad(
        name,
        format!("N = `{n}` is not an integer in 1..={MAX_POINTS}"),
        form,
    )
}

impl Rule<3> {
    /// `n` i.i.d. uniform points on $S^2$ with weights $1/n$, drawn from `seed`:
    /// the rule named `montecarlo:N:seed=S`, without going through its name.
    ///
    /// # Errors
    /// [`QuadratureError::BadName`] for `n` outside `1..=`[`MAX_POINTS`].
    pub fn monte_carlo(n: usize, seed: u64) -> Result<Self, QuadratureError> {
        checked_montecarlo(n, seed)
    }
}

impl Rule<2> {
    /// `n` i.i.d. uniform points on $S^1$ with weights $1/n$, drawn from `seed`:
    /// the rule named `montecarlo:N:seed=S`, without going through its name.
    ///
    /// # Errors
    /// [`QuadratureError::BadName`] for `n` outside `1..=`[`MAX_POINTS`].
    pub fn monte_carlo(n: usize, seed: u64) -> Result<Self, QuadratureError> {
        checked_montecarlo(n, seed)
    }
}

/// [`random::montecarlo`] without the antithetic option, after the range check
/// of the named form.
fn checked_montecarlo<const D: usize>(n: usize, seed: u64) -> Result<Rule<D>, QuadratureError>
where
    random::Uniform: random::UniformDirection<D>,
{
    if !(1..=MAX_POINTS).contains(&n) {
        let name = format!("montecarlo:{n}:seed={seed}");
        return Err(count_error(&name, &n.to_string(), MONTECARLO_FORM));
    }
    Ok(random::montecarlo(n, seed, false))
}

fn parse_seed(name: &str, seed: &str, form: &'static str) -> Result<u64, QuadratureError> {
    seed.parse().map_err(|_| {
        bad(
            name,
            format!("seed `{seed}` is not an integer in 0..=2^64-1"),
            form,
        )
    })
}

fn montecarlo<const D: usize>(name: &str, args: &[&str]) -> Result<Rule<D>, QuadratureError>
where
    random::Uniform: random::UniformDirection<D>,
{
    let Some((n, options)) = args.split_first() else {
        return Err(bad(
            name,
            "the number of points N is missing".to_owned(),
            MONTECARLO_FORM,
        ));
    };
    let n = parse_count(name, n, MONTECARLO_FORM)?;
    let (mut seed, mut antithetic) = (None, false);
    for option in options {
        let twice = || {
            bad(
                name,
                format!("`{option}` is given twice; keep one"),
                MONTECARLO_FORM,
            )
        };
        match option.strip_prefix("seed=") {
            Some(_) if seed.is_some() => return Err(twice()),
            Some(s) => seed = Some(parse_seed(name, s, MONTECARLO_FORM)?),
            None if *option == "antithetic" && antithetic => return Err(twice()),
            None if *option == "antithetic" => antithetic = true,
            None => {
                let reason = format!("unknown option `{option}`");
                return Err(bad(name, reason, MONTECARLO_FORM));
            }
        }
    }
    if antithetic && !n.is_multiple_of(2) {
        let reason = format!(
            "N = {n} is odd: an antithetic rule is N/2 points and their opposites; give an even N"
        );
        return Err(bad(name, reason, MONTECARLO_FORM));
    }
    Ok(random::montecarlo(n, seed.unwrap_or(0), antithetic))
}

fn bad(name: &str, reason: String, form: &'static str) -> QuadratureError {
    QuadratureError::BadName {
        name: name.to_owned(),
        reason,
        form,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn montecarlo_form_states_the_real_limit() {
        assert!(
            MONTECARLO_FORM.contains(&format!("N <= {MAX_POINTS}")),
            "{MONTECARLO_FORM}"
        );
    }

    #[test]
    fn monte_carlo_is_the_named_rule() {
        for (n, seed) in [(1, 0), (37, 7), (1000, 42)] {
            let name = format!("montecarlo:{n}:seed={seed}");
            assert_eq!(
                Rule::<3>::monte_carlo(n, seed).as_ref(),
                Ok(sphere(&name).expect("valid name").as_ref())
            );
            assert_eq!(
                Rule::<2>::monte_carlo(n, seed).as_ref(),
                Ok(circle(&name).expect("valid name").as_ref())
            );
        }
        for n in [0, MAX_POINTS + 1] {
            let named = sphere(&format!("montecarlo:{n}:seed=3")).map(|_| ());
            assert_eq!(Rule::<3>::monte_carlo(n, 3).map(|_| ()), named);
            assert!(
                matches!(named, Err(QuadratureError::BadName { form, .. }) if form == MONTECARLO_FORM)
            );
        }
    }

    #[test]
    fn lookups_by_degree_borrow_the_built_in_rules() {
        assert!(matches!(sphere_by_degree(17), Ok(Cow::Borrowed(_))));
        assert!(matches!(circle_by_degree(9), Ok(Cow::Borrowed(_))));
        assert!(matches!(circle_by_degree(10), Ok(Cow::Owned(_))));
    }

    #[test]
    fn long_name_lists_are_summarised() {
        assert_eq!(summary(&["a", "b"]), "a, b");
        assert_eq!(
            summary(&["a", "b", "c", "d", "e", "f"]),
            "a, b, …, f (6 rules)"
        );
    }
}
