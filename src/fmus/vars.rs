//! Building an FMU's variable table: the single source of truth of its
//! variables (name, value reference, causality, variability, initial, unit,
//! start, description), declared in blocks ([`Block`]) whose value
//! references never move: those a block had at r23 are frozen, a variable
//! added later takes the next one of its block's reserved range.
//!
//! Also the unit table (SI base-unit exponents, `deg` display units on angles)
//! shared by both FMUs, and the value store [`Values`] the models keep their
//! variables in (indexed by value reference).

use crate::fmi::fields::{FieldError, FieldWriter, Fields};
use model_description::*;

/// First value reference of the reserved ranges: above every value reference
/// of r23 (the plant's 0..=127, the controller's 0..=178).
pub const RESERVED_FROM: u32 = 1000;

/// Number of value references in each block's reserved range.
pub const RESERVED_LEN: u32 = 100;

/// A block of declarations (the robot parameters, the start values, each
/// law's gains, the outputs, ...) and where its value references come from.
/// The first `frozen` scalars a block declares are those it had at r23: they
/// take the value references of that release, which followed the declaration
/// order (the table's frozen cursor, shared by all blocks); every scalar after
/// them takes the next value reference of the block's reserved range
/// `reserve..reserve + RESERVED_LEN`. So a variable appended to a block, or a
/// new block anywhere, moves no existing value reference; one inserted among
/// a block's frozen variables would, and `tests/value_references.rs` fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Block {
    pub name: &'static str,
    frozen: u32,
    reserve: u32,
}

impl Block {
    /// A block that had `frozen` scalars at r23; later ones from `reserve`.
    pub const fn frozen(name: &'static str, frozen: u32, reserve: u32) -> Self {
        assert!(reserve >= RESERVED_FROM && reserve.is_multiple_of(RESERVED_LEN));
        Block {
            name,
            frozen,
            reserve,
        }
    }

    /// A block added after r23: every value reference from `reserve`.
    pub const fn new(name: &'static str, reserve: u32) -> Self {
        Block::frozen(name, 0, reserve)
    }
}

/// The block being declared and how many scalars it has declared so far.
#[derive(Clone, Copy, Debug)]
struct Open {
    block: Block,
    declared: u32,
}

/// The value references of a vector variable `name[1]` .. `name[N]`, in
/// element order: the typed handle code reads and writes it through (no
/// arithmetic on value references).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VecVr<const N: usize>([u32; N]);

impl<const N: usize> VecVr<N> {
    /// The elements' value references, in order.
    pub fn vrs(&self) -> [u32; N] {
        self.0
    }

    /// The elements' value references, borrowed.
    pub fn as_slice(&self) -> &[u32] {
        &self.0
    }

    /// The value reference of the first element (the FMI 3.0 array's).
    pub fn first(&self) -> u32 {
        self.0[0]
    }

    /// Whether `vr` is one of the elements.
    pub fn contains(&self, vr: u32) -> bool {
        self.0.contains(&vr)
    }

    /// The 0-based element index of `vr`, if it is one.
    pub fn position(&self, vr: u32) -> Option<usize> {
        self.0.iter().position(|v| *v == vr)
    }

    /// The current values.
    pub fn get(&self, vals: &Values) -> nalgebra::SVector<f64, N> {
        nalgebra::SVector::<f64, N>::from_fn(|i, _| vals.get(self.0[i]))
    }

    /// Sets every element (`v` has `N` values).
    pub fn set(&self, vals: &mut Values, v: &[f64]) {
        assert_eq!(v.len(), N, "a vector of {N} values");
        for (vr, x) in self.0.iter().zip(v) {
            vals.set(*vr, *x);
        }
    }
}

/// The [`crate::fmi::FmuModel`] accessors of Integer, Enumeration and Boolean
/// variables for an FMU model whose values are in `self.vals` ([`Values`]):
/// reads straight from `self.vals`, writes through the model's own
/// `self.$set(vr, x)` (which checks the declared range and marks what the
/// new value invalidates); put inside the `impl`.
macro_rules! discrete_accessors {
    ($set:ident) => {
        fn get_integer(&mut self, vr: u32) -> i32 {
            self.vals.int(vr)
        }

        fn get_boolean(&mut self, vr: u32) -> bool {
            self.vals.flag(vr)
        }

        fn set_integer(&mut self, vr: u32, value: i32) -> ModelResult {
            self.$set(vr, value as f64)
        }

        fn set_boolean(&mut self, vr: u32, value: bool) -> ModelResult {
            self.$set(vr, value as i32 as f64)
        }
    };
}
pub(crate) use discrete_accessors;

/// An FMU's table, built once by `$build` (`fn() -> (ModelDescription,
/// $vrs, Ranges)`), and its accessors: `description()` (the
/// modelDescription, single source of truth of the variables), `vrs()` (the
/// value references), `ranges()` (the declared ranges, what `fmi2Set*`
/// accepts), `is_input(vr)` and `is_output(vr)`.
macro_rules! fmu_table {
    ($vrs:ty, $build:path) => {
        /// The table and each value reference's causality.
        type Built = (ModelDescription, $vrs, Ranges, Vec<Option<Causality>>);

        fn table() -> &'static Built {
            static TABLE: std::sync::OnceLock<Built> = std::sync::OnceLock::new();
            TABLE.get_or_init(|| {
                let (md, vrs, ranges) = $build();
                let causalities = $crate::fmus::vars::causalities(&md);
                (md, vrs, ranges, causalities)
            })
        }

        /// The declared range of each variable (what `fmi2Set*` accepts).
        pub fn ranges() -> &'static Ranges {
            &table().2
        }

        /// The modelDescription (single source of truth of the variables).
        pub fn description() -> &'static ModelDescription {
            &table().0
        }

        /// The value references.
        pub fn vrs() -> &'static $vrs {
            &table().1
        }

        #[allow(dead_code)]
        fn is_input(vr: u32) -> bool {
            table().3.get(vr as usize) == Some(&Some(Causality::Input))
        }

        #[allow(dead_code)]
        fn is_output(vr: u32) -> bool {
            table().3.get(vr as usize) == Some(&Some(Causality::Output))
        }
    };
}
pub(crate) use fmu_table;

/// An Enumeration type from `(item name, value, item description)` rows.
pub fn enumeration(name: &str, description: &str, items: &[(&str, i32, &str)]) -> EnumerationType {
    EnumerationType {
        name: name.into(),
        description: description.into(),
        items: items
            .iter()
            .map(|(n, v, d)| EnumItem {
                name: (*n).into(),
                value: *v,
                description: (*d).into(),
            })
            .collect(),
    }
}

/// The interval a single value must lie in: its bounds are the variable's
/// `min`/`max` in the modelDescription (which are inclusive), an open end is
/// enforced by the FMU. Checked at `fmi2Set*` time ([`Ranges::check`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub lo: f64,
    pub lo_open: bool,
    pub hi: f64,
    pub hi_open: bool,
}

impl Range {
    /// `(0, inf)`.
    pub const POSITIVE: Range = Range::new(0.0, true, f64::INFINITY, true);
    /// `[0, inf)`.
    pub const NON_NEGATIVE: Range = Range::new(0.0, false, f64::INFINITY, true);

    pub const fn new(lo: f64, lo_open: bool, hi: f64, hi_open: bool) -> Self {
        Range {
            lo,
            lo_open,
            hi,
            hi_open,
        }
    }
    /// `(lo, hi)`.
    pub const fn open(lo: f64, hi: f64) -> Self {
        Range::new(lo, true, hi, true)
    }
    /// `[lo, hi]`.
    pub const fn closed(lo: f64, hi: f64) -> Self {
        Range::new(lo, false, hi, false)
    }

    pub fn contains(&self, x: f64) -> bool {
        let above = if self.lo_open {
            x > self.lo
        } else {
            x >= self.lo
        };
        let below = if self.hi_open {
            x < self.hi
        } else {
            x <= self.hi
        };
        above && below
    }

    /// The finite bounds, as the modelDescription's `min`/`max`.
    fn min_max(&self) -> (Option<f64>, Option<f64>) {
        (
            Some(self.lo).filter(|x| x.is_finite()),
            Some(self.hi).filter(|x| x.is_finite()),
        )
    }
}

impl std::fmt::Display for Range {
    /// `> 0`, `>= 0`, `in (0, 0.5)`, `in [1, 4]`, ...
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use crate::fmtnum::Num;
        match (self.lo.is_finite(), self.hi.is_finite()) {
            (true, false) => write!(
                f,
                "{} {}",
                if self.lo_open { ">" } else { ">=" },
                Num(self.lo)
            ),
            (false, true) => write!(
                f,
                "{} {}",
                if self.hi_open { "<" } else { "<=" },
                Num(self.hi)
            ),
            _ => write!(
                f,
                "in {}{}, {}{}",
                if self.lo_open { '(' } else { '[' },
                Num(self.lo),
                Num(self.hi),
                if self.hi_open { ')' } else { ']' }
            ),
        }
    }
}

/// One variable's declared range, with its name and what a message says of it.
#[derive(Clone, Debug)]
struct Declared {
    name: String,
    parameter: bool,
    range: Range,
    /// "in (0, 0.5)", "one of 1 (off), 2 (on)", ...
    what: String,
}

/// The declared ranges of an FMU's variables, by value reference.
#[derive(Clone, Debug, Default)]
pub struct Ranges(Vec<Option<Declared>>);

impl Ranges {
    /// `Ok` when variable `vr` may hold `x`, else an error that names the
    /// variable, the value and the range.
    pub fn check(&self, vr: u32, x: f64) -> crate::fmi::ModelResult {
        match self.0.get(vr as usize) {
            Some(Some(d)) if !d.range.contains(x) => Err(crate::fmi::ModelError::error(format!(
                "{} {} = {} must be {}; nothing was set",
                if d.parameter { "parameter" } else { "variable" },
                d.name,
                crate::fmtnum::Num(x),
                d.what
            ))),
            _ => Ok(()),
        }
    }

    /// What variable `vr` must be ("> 0", "in (0, 0.5)", "one of 1 (off), ..."), if it has a range.
    pub fn describe(&self, vr: u32) -> Option<&str> {
        self.0.get(vr as usize)?.as_ref().map(|d| d.what.as_str())
    }

    /// [`Ranges::check`] of every value (a deserialized FMU state).
    pub fn check_all(&self, vals: &Values) -> crate::fmi::ModelResult {
        (0..self.0.len() as u32).try_for_each(|vr| self.check(vr, vals.get(vr)))
    }
}

/// Causality, variability and initial of a fixed exact parameter, of a
/// continuous input and of a continuous calculated output.
const PARAMETER: (Causality, Variability, Option<Initial>) = (
    Causality::Parameter,
    Variability::Fixed,
    Some(Initial::Exact),
);
const INPUT: (Causality, Variability, Option<Initial>) =
    (Causality::Input, Variability::Continuous, None);
const OUTPUT: (Causality, Variability, Option<Initial>) = (
    Causality::Output,
    Variability::Continuous,
    Some(Initial::Calculated),
);

/// A continuous calculated local (a continuous state, a state derivative).
const LOCAL: (Causality, Variability, Option<Initial>) = (
    Causality::Local,
    Variability::Continuous,
    Some(Initial::Calculated),
);

/// Collects the variables of one FMU.
#[derive(Default)]
pub struct Table {
    pub vars: Vec<ScalarVariable>,
    /// The Enumeration types the variables declare.
    pub types: Vec<EnumerationType>,
    /// The range of each variable (index = value reference).
    ranges: Vec<Option<Declared>>,
    /// The range [`Table::within`] gives the next declaration.
    next_range: Option<Range>,
    /// The next frozen value reference (r23's, in declaration order).
    cursor: u32,
    /// The block being declared ([`Table::block`]).
    open: Option<Open>,
    /// The blocks declared before it.
    closed: Vec<Block>,
}

/// A Real variable's unit and display unit.
#[derive(Clone, Copy)]
pub struct U(pub &'static str);

impl Table {
    /// The next declaration's values must lie in `r` (every element of a
    /// vector): a Real's `min`/`max` are its bounds, and `fmi2Set*` refuses
    /// a value outside it. Integer and Enumeration declarations range over
    /// their `min`/`max` anyway.
    pub fn within(&mut self, r: Range) -> &mut Self {
        self.next_range = Some(r);
        self
    }

    /// The declared ranges (read by the FMU's `fmi2Set*`).
    pub fn ranges(&self) -> Ranges {
        Ranges(self.ranges.clone())
    }

    /// The declarations that follow are block `b`'s (until the next block).
    pub fn block(&mut self, b: Block) -> &mut Self {
        self.close_block();
        if let Some(c) = self.closed.iter().find(|c| c.reserve == b.reserve) {
            panic!(
                "blocks {} and {} share the reserved range from {}",
                c.name, b.name, b.reserve
            );
        }
        self.open = Some(Open {
            block: b,
            declared: 0,
        });
        self
    }

    /// Ends the open block: it must have declared at least its frozen variables.
    fn close_block(&mut self) {
        if let Some(o) = self.open.take() {
            assert!(
                o.declared >= o.block.frozen,
                "block {} declares {} scalars, fewer than the {} it had at r23: \
                 a removed variable would move the value references after it",
                o.block.name,
                o.declared,
                o.block.frozen
            );
            self.closed.push(o.block);
        }
    }

    /// The value reference of the next scalar of the open block.
    fn next_vr(&mut self, name: &str) -> u32 {
        let o = self
            .open
            .as_mut()
            .unwrap_or_else(|| panic!("{name} is declared outside a block"));
        let vr = if o.declared < o.block.frozen {
            self.cursor += 1;
            self.cursor - 1
        } else {
            let extra = o.declared - o.block.frozen;
            assert!(
                extra < RESERVED_LEN,
                "block {} has used its reserved range",
                o.block.name
            );
            o.block.reserve + extra
        };
        o.declared += 1;
        assert!(
            self.vars.iter().all(|v| v.value_reference != vr),
            "{name}: value reference {vr} is taken"
        );
        vr
    }

    fn push(
        &mut self,
        name: String,
        causality: Causality,
        variability: Variability,
        initial: Option<Initial>,
        mut var_type: VarType,
        description: &str,
    ) -> u32 {
        let vr = self.next_vr(&name);
        let range = match &mut var_type {
            VarType::Real { min, max, .. } => self.next_range.inspect(|r| {
                (*min, *max) = r.min_max();
            }),
            VarType::Integer { min, max, .. } | VarType::Enumeration { min, max, .. } => {
                assert!(
                    self.next_range.is_none(),
                    "{name}: an Integer ranges over its min/max"
                );
                match (min, max) {
                    (Some(lo), Some(hi)) if (*lo, *hi) != (i32::MIN, i32::MAX) => {
                        Some(Range::closed(*lo as f64, *hi as f64))
                    }
                    _ => None,
                }
            }
            VarType::Boolean { .. } => {
                assert!(self.next_range.is_none(), "{name}: a Boolean has no range");
                None
            }
        };
        let what = range.map(|r| match &var_type {
            VarType::Enumeration { declared_type, .. } => {
                let ty = self
                    .types
                    .iter()
                    .find(|t| &t.name == declared_type)
                    .unwrap();
                let items: Vec<String> = ty
                    .items
                    .iter()
                    .map(|i| format!("{} ({})", i.value, i.name))
                    .collect();
                format!("one of {}", items.join(", "))
            }
            _ => r.to_string(),
        });
        if let (Some(r), Some(start)) = (range, var_type_start(&var_type)) {
            assert!(r.contains(start), "{name}: start value {start} outside {r}");
        }
        if self.ranges.len() <= vr as usize {
            self.ranges.resize(vr as usize + 1, None);
        }
        self.ranges[vr as usize] = range.zip(what).map(|(range, what)| Declared {
            name: name.clone(),
            parameter: causality == Causality::Parameter,
            range,
            what,
        });
        self.vars.push(ScalarVariable {
            name,
            value_reference: vr,
            description: description.to_string(),
            causality,
            variability,
            initial,
            var_type,
        });
        vr
    }

    fn real_type(unit: U, start: Option<f64>) -> VarType {
        let display_unit = display_unit_of(unit.0).map(str::to_string);
        VarType::Real {
            unit: if unit.0.is_empty() {
                None
            } else {
                Some(unit.0.to_string())
            },
            display_unit,
            start,
            min: None,
            max: None,
        }
    }

    /// Real variables `name[1]`, `name[2]`, ... (`name` alone when `indexed`
    /// is false), one per start value, of causality, variability and initial
    /// `kind`; returns their value references.
    fn reals<const N: usize>(
        &mut self,
        name: &str,
        indexed: bool,
        kind: (Causality, Variability, Option<Initial>),
        unit: U,
        starts: [Option<f64>; N],
        description: &str,
    ) -> [u32; N] {
        let mut vrs = [0; N];
        for (i, s) in starts.iter().enumerate() {
            let n = if indexed {
                format!("{name}[{}]", i + 1)
            } else {
                name.to_string()
            };
            let (causality, variability, initial) = kind;
            vrs[i] = self.push(
                n,
                causality,
                variability,
                initial,
                Self::real_type(unit, *s),
                description,
            );
        }
        // the range given by `within` applied to every element
        self.next_range = None;
        vrs
    }

    /// Real parameters `name[1]` .. `name[N]` (fixed, exact) with start values `start`.
    pub fn real_params<const N: usize>(
        &mut self,
        name: &str,
        unit: U,
        start: &[f64; N],
        description: &str,
    ) -> VecVr<N> {
        VecVr(self.reals(name, true, PARAMETER, unit, start.map(Some), description))
    }

    /// One scalar Real parameter.
    pub fn real_param(&mut self, name: &str, unit: U, start: f64, description: &str) -> u32 {
        let [vr] = self.reals(name, false, PARAMETER, unit, [Some(start)], description);
        vr
    }

    /// Continuous Real inputs `name[1]` .. `name[N]` with start values `start`.
    pub fn real_inputs<const N: usize>(
        &mut self,
        name: &str,
        unit: U,
        start: &[f64; N],
        description: &str,
    ) -> VecVr<N> {
        VecVr(self.reals(name, true, INPUT, unit, start.map(Some), description))
    }

    /// Continuous Real outputs `name[1]` .. `name[N]`.
    pub fn real_outputs<const N: usize>(
        &mut self,
        name: &str,
        unit: U,
        description: &str,
    ) -> VecVr<N> {
        VecVr(self.reals(name, true, OUTPUT, unit, [None; N], description))
    }

    /// Continuous calculated Real locals `name[1]` .. `name[N]` (continuous
    /// states, for Model Exchange).
    pub fn real_locals<const N: usize>(
        &mut self,
        name: &str,
        unit: U,
        description: &str,
    ) -> VecVr<N> {
        VecVr(self.reals(name, true, LOCAL, unit, [None; N], description))
    }

    /// The derivatives `der(name[1])` .. `der(name[N])` of the locals
    /// [`Table::real_locals`] declared as `name` (continuous calculated
    /// locals).
    pub fn real_derivatives<const N: usize>(
        &mut self,
        name: &str,
        unit: U,
        description: &str,
    ) -> VecVr<N> {
        let mut vrs = [0; N];
        for (i, vr) in vrs.iter_mut().enumerate() {
            let (causality, variability, initial) = LOCAL;
            *vr = self.push(
                format!("der({name}[{}])", i + 1),
                causality,
                variability,
                initial,
                Self::real_type(unit, None),
                description,
            );
        }
        self.next_range = None;
        VecVr(vrs)
    }

    /// One scalar continuous Real output.
    pub fn real_output(&mut self, name: &str, unit: U, description: &str) -> u32 {
        let [vr] = self.reals(name, false, OUTPUT, unit, [None], description);
        vr
    }

    /// An Integer parameter in `[min, max]`.
    pub fn int_param(
        &mut self,
        name: &str,
        start: i32,
        min: i32,
        max: i32,
        description: &str,
    ) -> u32 {
        self.push(
            name.to_string(),
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            VarType::Integer {
                start: Some(start),
                min: Some(min),
                max: Some(max),
            },
            description,
        )
    }

    /// An Enumeration parameter of type `ty` (added to the type definitions
    /// once), starting at the item named `start`, with `min`/`max` its
    /// smallest and largest item values.
    pub fn enum_param(
        &mut self,
        name: &str,
        ty: &EnumerationType,
        start: &str,
        description: &str,
    ) -> u32 {
        let value = |n: &str| {
            ty.items
                .iter()
                .find(|i| i.name == n)
                .unwrap_or_else(|| panic!("{} has no item {n}", ty.name))
                .value
        };
        if !self.types.iter().any(|t| t.name == ty.name) {
            self.types.push(ty.clone());
        }
        self.push(
            name.to_string(),
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            VarType::Enumeration {
                declared_type: ty.name.clone(),
                start: Some(value(start)),
                min: ty.items.iter().map(|i| i.value).min(),
                max: ty.items.iter().map(|i| i.value).max(),
            },
            description,
        )
    }

    /// A Boolean parameter.
    pub fn bool_param(&mut self, name: &str, start: bool, description: &str) -> u32 {
        self.push(
            name.to_string(),
            Causality::Parameter,
            Variability::Fixed,
            Some(Initial::Exact),
            VarType::Boolean { start: Some(start) },
            description,
        )
    }

    /// A discrete Integer input with start value `start`.
    pub fn int_input(&mut self, name: &str, start: i32, description: &str) -> u32 {
        self.push(
            name.to_string(),
            Causality::Input,
            Variability::Discrete,
            None,
            VarType::Integer {
                start: Some(start),
                min: None,
                max: None,
            },
            description,
        )
    }

    /// A discrete Integer output (`initial="calculated"`).
    pub fn int_output(&mut self, name: &str, description: &str) -> u32 {
        self.push(
            name.to_string(),
            Causality::Output,
            Variability::Discrete,
            Some(Initial::Calculated),
            VarType::Integer {
                start: None,
                min: None,
                max: None,
            },
            description,
        )
    }

    /// The value reference of the variable `name` (panics if there is none:
    /// the tables are fixed at build time).
    pub fn vr(&self, name: &str) -> u32 {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .value_reference
    }

    /// The 1-based index in `ModelVariables` of the variable `vr`.
    pub fn index_of_vr(&self, vr: u32) -> usize {
        self.vars
            .iter()
            .position(|v| v.value_reference == vr)
            .unwrap_or_else(|| panic!("no variable has value reference {vr}"))
            + 1
    }

    /// Value references of every variable whose name is `name` or starts
    /// with `name[` (a vector), in table order.
    pub fn vrs_of(&self, names: &[&str]) -> Vec<u32> {
        let mut out = Vec::new();
        for n in names {
            let before = out.len();
            for v in &self.vars {
                if v.name == *n || v.name.strip_prefix(n).is_some_and(|r| r.starts_with('[')) {
                    out.push(v.value_reference);
                }
            }
            assert!(out.len() > before, "no variable {n}");
        }
        out
    }

    /// `ModelStructure`: every output, in index order, as an output and an
    /// initial unknown. `feedthrough(vr)` lists the input vrs an output depends on
    /// directly at communication points; `initial(vr)` the knowns of
    /// Initialization Mode (inputs, and parameters with `initial="exact"`,
    /// FMI 2.0 section 2.2.8) its initial value depends on. Both lists are
    /// written as `dependencies` (sorted indices); a known that is not an
    /// input or an exact parameter is a bug of the table (panics at build).
    pub fn model_structure(
        &self,
        feedthrough: impl Fn(u32) -> Vec<u32>,
        initial: impl Fn(u32) -> Vec<u32>,
    ) -> ModelStructure {
        let index_of = |vr: u32| {
            self.vars
                .iter()
                .position(|v| v.value_reference == vr)
                .unwrap()
                + 1
        };
        let mut ms = ModelStructure::default();
        for (i, v) in self.vars.iter().enumerate() {
            if v.causality == Causality::Output {
                let mut deps: Vec<usize> = feedthrough(v.value_reference)
                    .into_iter()
                    .map(index_of)
                    .collect();
                deps.sort_unstable();
                ms.outputs.push(Unknown {
                    index: i + 1,
                    dependencies: Some(deps),
                });
                let mut known: Vec<usize> = initial(v.value_reference)
                    .into_iter()
                    .map(|vr| {
                        let k = &self.vars[index_of(vr) - 1];
                        assert!(
                            k.causality == Causality::Input
                                || (k.causality == Causality::Parameter
                                    && k.initial == Some(Initial::Exact)),
                            "{}: initial dependency {} is not a known of Initialization Mode",
                            v.name,
                            k.name
                        );
                        index_of(vr)
                    })
                    .collect();
                known.sort_unstable();
                known.dedup();
                ms.initial_unknowns.push(Unknown {
                    index: i + 1,
                    dependencies: Some(known),
                });
            }
        }
        ms
    }
}

impl Table {
    /// The FMU's modelDescription from this table: the layer's capabilities
    /// and log categories, the units the variables use, the default experiment
    /// both FMUs share (0 to 15 s in 1 ms steps, docs/interface.md), and the GUID.
    pub fn into_description(
        mut self,
        model_identifier: &str,
        description: &str,
        model_structure: ModelStructure,
    ) -> ModelDescription {
        self.close_block();
        ModelDescription {
            model_name: model_identifier.to_string(),
            guid: String::new(),
            description: description.to_string(),
            author: "spacerobot developers".to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            generation_tool: format!("fmu-build {}", env!("CARGO_PKG_VERSION")),
            co_simulation: crate::fmi::co_simulation_capabilities(model_identifier),
            model_exchange: None,
            units: units(&self.vars),
            type_definitions: self.types,
            log_categories: crate::fmi::log_categories(),
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(15.0),
                tolerance: None,
                step_size: Some(1e-3),
            }),
            variables: self.vars,
            model_structure,
        }
        .with_guid()
    }
}

fn display_unit_of(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        "rad/s2" => Some("deg/s2"),
        _ => None,
    }
}

/// A variable's start value as a number.
fn var_type_start(t: &VarType) -> Option<f64> {
    match *t {
        VarType::Real { start, .. } => start,
        VarType::Integer { start, .. } | VarType::Enumeration { start, .. } => start.map(f64::from),
        VarType::Boolean { start } => start.map(|b| b as i32 as f64),
    }
}

/// SI base-unit exponents of a unit written as factors joined by `.`, with
/// at most one `/` and powers as digit suffixes (`kg.m2/s`, `N/m2`,
/// `rad/s2`), over the base units `kg`, `m`, `s`, `rad` and the derived `N`
/// (`kg.m/s2`) and `J` (`kg.m2/s2`). Panics on anything else: the units are
/// fixed when the FMUs are built.
pub fn base_unit(unit: &str) -> BaseUnit {
    let mut b = BaseUnit {
        factor: 1.0,
        ..Default::default()
    };
    let (num, den) = unit.split_once('/').unwrap_or((unit, ""));
    for (part, sign) in [(num, 1), (den, -1)] {
        for factor in part.split('.').filter(|f| !f.is_empty()) {
            let digits = factor.trim_start_matches(|c: char| c.is_ascii_alphabetic());
            let name = &factor[..factor.len() - digits.len()];
            let power = if digits.is_empty() {
                1
            } else {
                digits
                    .parse::<i32>()
                    .unwrap_or_else(|_| panic!("unit {unit}: bad power in {factor}"))
            } * sign;
            let (kg, m, s, rad) = match name {
                "kg" => (1, 0, 0, 0),
                "m" => (0, 1, 0, 0),
                "s" => (0, 0, 1, 0),
                "rad" => (0, 0, 0, 1),
                "N" => (1, 1, -2, 0),
                "J" => (1, 2, -2, 0),
                _ => panic!("unit {unit}: unknown factor {name}"),
            };
            b.kg += kg * power;
            b.m += m * power;
            b.s += s * power;
            b.rad += rad * power;
        }
    }
    b
}

/// The unit definitions of the units `used` declares, in order of first
/// use: SI base-unit exponents from [`base_unit`], `deg` display units on
/// angles and angular rates.
pub fn units(used: &[ScalarVariable]) -> Vec<Unit> {
    let deg = 180.0 / std::f64::consts::PI;
    let mut names: Vec<&str> = Vec::new();
    for v in used {
        if let VarType::Real { unit: Some(u), .. } = &v.var_type {
            if !names.contains(&u.as_str()) {
                names.push(u);
            }
        }
    }
    names
        .into_iter()
        .map(|name| Unit {
            name: name.to_string(),
            base: base_unit(name),
            display_units: display_unit_of(name)
                .map(|d| {
                    vec![DisplayUnit {
                        name: d.to_string(),
                        factor: deg,
                        offset: 0.0,
                    }]
                })
                .unwrap_or_default(),
        })
        .collect()
}

/// The causality of each variable of `md`, indexed by value reference.
pub fn causalities(md: &ModelDescription) -> Vec<Option<Causality>> {
    let mut out = vec![None; Values::start(&md.variables).0.len()];
    for v in &md.variables {
        out[v.value_reference as usize] = Some(v.causality);
    }
    out
}

/// The outputs read in Initialization Mode, computed on a copy of the model
/// whose values are `from`: when that succeeded (`computed`), every output of
/// `md` is copied into `to`; otherwise `to` keeps its values and the read is
/// a warning that says why.
pub fn take_initial_outputs(
    md: &ModelDescription,
    to: &mut Values,
    from: &Values,
    computed: crate::fmi::ModelResult,
) -> crate::fmi::ModelResult {
    if let Err(e) = computed {
        return Err(crate::fmi::ModelError {
            status: crate::fmi::ModelStatus::Warning,
            message: format!("outputs not computed in initialization mode: {}", e.message),
        });
    }
    for var in &md.variables {
        if var.causality == Causality::Output {
            to.set(var.value_reference, from.get(var.value_reference));
        }
    }
    Ok(())
}

/// How a variable's value is stored in an FMU state.
#[derive(Clone, Copy, PartialEq)]
enum Stored {
    /// One number (Real, Integer, Enumeration: exact as numbers).
    Number,
    /// One Boolean.
    Bool,
    /// An FMI 3.0 array's elements.
    Numbers,
}

/// The FMU-state fields of the values of `md`, one per FMI 3.0 variable (an
/// array, `q` for `q[1]` .. `q[6]`, is one field of its elements): the
/// field name `var.<name>`, the value references and how they are stored.
fn state_fields(md: &ModelDescription) -> Vec<(String, Vec<u32>, Stored)> {
    let v3 = model_description::fmi3::view(md).expect("the FMUs have an FMI 3.0 view");
    v3.variables
        .iter()
        .map(|v| {
            let vrs = v.elements.iter().map(|&i| md.variables[i].value_reference);
            let stored = match (v.is_array, v.var_type) {
                (true, _) => Stored::Numbers,
                (false, model_description::fmi3::Type3::Boolean) => Stored::Bool,
                (false, _) => Stored::Number,
            };
            (format!("var.{}", v.name), vrs.collect(), stored)
        })
        .collect()
}

/// Writes every variable's value into an FMU state, by name ([`state_fields`]).
pub fn write_values(w: &mut FieldWriter<'_>, md: &ModelDescription, vals: &Values) {
    for (name, vrs, stored) in state_fields(md) {
        match stored {
            Stored::Number => w.f64(&name, vals.get(vrs[0])),
            Stored::Bool => w.bool(&name, vals.flag(vrs[0])),
            Stored::Numbers => {
                let v: Vec<f64> = vrs.iter().map(|vr| vals.get(*vr)).collect();
                w.f64s(&name, &v)
            }
        };
    }
}

/// Reads what [`write_values`] wrote: every variable of `md` must be there.
pub fn read_values(f: &Fields<'_>, md: &ModelDescription) -> Result<Values, FieldError> {
    let mut vals = Values::start(&md.variables);
    for (name, vrs, stored) in state_fields(md) {
        match stored {
            Stored::Number => vals.set(vrs[0], f.f64(&name)?),
            Stored::Bool => vals.set(vrs[0], f64::from(u8::from(f.bool(&name)?))),
            Stored::Numbers => {
                for (vr, x) in vrs.iter().zip(f.f64s(&name, Some(vrs.len()))?) {
                    vals.set(*vr, x);
                }
            }
        }
    }
    Ok(vals)
}

/// The error of an FMU state that cannot be read; one saved by an older
/// build (an older state `version`) says so.
pub fn state_error(e: FieldError, model: &str) -> crate::fmi::ModelError {
    match e {
        FieldError::Version { found, reads, .. } if found < reads => {
            crate::fmi::ModelError::error(format!(
                "the {model} state was saved by an older build of this FMU (state version \
                 {found}, which stored the values by position); this FMU reads version {reads}, \
                 the values by variable name: save the state again with this build"
            ))
        }
        e => e.into(),
    }
}

/// Every variable's current value, indexed by value reference (Integer and
/// Boolean values are stored exactly as f64).
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

impl Values {
    /// Start values of a table (outputs 0), indexed by value reference (a
    /// value reference no variable has holds 0).
    pub fn start(vars: &[ScalarVariable]) -> Self {
        let len = vars.iter().map(|v| v.value_reference as usize + 1).max();
        let mut vals = vec![0.0; len.unwrap_or(0)];
        for v in vars {
            vals[v.value_reference as usize] = v.start_as_f64().unwrap_or(0.0);
        }
        Values(vals)
    }
    #[inline]
    pub fn get(&self, vr: u32) -> f64 {
        self.0[vr as usize]
    }
    #[inline]
    pub fn set(&mut self, vr: u32, v: f64) {
        self.0[vr as usize] = v;
    }
    /// `fmi2Set*` of variable `vr`: `v` after [`Ranges::check`].
    pub fn set_checked(&mut self, ranges: &Ranges, vr: u32, v: f64) -> crate::fmi::ModelResult {
        ranges.check(vr, v)?;
        self.set(vr, v);
        Ok(())
    }
    /// An Integer or Enumeration value.
    #[inline]
    pub fn int(&self, vr: u32) -> i32 {
        self.get(vr) as i32
    }
    /// A Boolean value.
    #[inline]
    pub fn flag(&self, vr: u32) -> bool {
        self.get(vr) != 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base_units_of_compound_units() {
        let e = |u: &str| {
            let b = base_unit(u);
            (b.kg, b.m, b.s, b.rad, b.factor)
        };
        assert_eq!(e("N/m2"), (1, -1, -2, 0, 1.0));
        assert_eq!(e("N.m"), e("J"));
        assert_eq!(e("kg.m2/s"), (1, 2, -1, 0, 1.0));
        assert_eq!(e("rad/s2"), (0, 0, -2, 1, 1.0));
        assert_eq!(e("kg/m3"), (1, -3, 0, 0, 1.0));
        assert!(std::panic::catch_unwind(|| base_unit("furlong")).is_err());
    }

    /// Declares `x[1..2]` (and `y` when `append`) in block A, a new block C
    /// (when `new_block`), then `z` in block B; the value references and the
    /// range check of `y`.
    fn declare(append: bool, new_block: bool) -> ([u32; 2], Option<u32>, u32, Ranges) {
        const A: Block = Block::frozen("a", 2, 1000);
        const B: Block = Block::frozen("b", 1, 1100);
        let mut t = Table::default();
        let x = t.block(A).real_outputs::<2>("x", U(""), "x");
        let y = append.then(|| t.within(Range::POSITIVE).real_param("y", U(""), 1.0, "y"));
        if new_block {
            t.block(Block::new("c", 1200)).real_output("c", U(""), "c");
        }
        let z = t.block(B).real_param("z", U(""), 0.0, "z");
        (x.vrs(), y, z, t.ranges())
    }

    #[test]
    fn appended_variables_and_new_blocks_move_no_value_reference() {
        let (x, y, z, _) = declare(false, false);
        assert_eq!((x, y, z), ([0, 1], None, 2));
        let (x, y, z, ranges) = declare(true, true);
        assert_eq!((x, y, z), ([0, 1], Some(1000), 2));
        assert!(ranges.check(1000, 0.0).is_err() && ranges.check(1000, 2.0).is_ok());
        assert!(ranges.check(2, -1.0).is_ok());
    }

    #[test]
    fn a_block_with_fewer_variables_than_it_had_is_refused() {
        let r = std::panic::catch_unwind(|| {
            let mut t = Table::default();
            t.block(Block::frozen("a", 2, 1000))
                .real_output("x", U(""), "x");
            t.block(Block::new("b", 1100));
        });
        assert!(r.is_err());
    }

    #[test]
    fn values_are_indexed_by_value_reference() {
        let mut t = Table::default();
        t.block(Block::frozen("a", 1, 1000))
            .real_param("x", U(""), 3.0, "x");
        t.real_param("y", U(""), 4.0, "y");
        let vals = Values::start(&t.vars);
        assert_eq!((vals.get(0), vals.get(1000)), (3.0, 4.0));
        let mut v = vals.clone();
        let h = VecVr([1000, 0]);
        h.set(&mut v, &[5.0, 6.0]);
        assert_eq!(h.get(&v).as_slice(), &[5.0, 6.0]);
        assert_eq!(
            (v.get(0), h.position(0), h.contains(1)),
            (6.0, Some(1), false)
        );
    }

    #[test]
    fn ranges_say_what_they_are() {
        assert_eq!(Range::POSITIVE.to_string(), "> 0");
        assert_eq!(Range::NON_NEGATIVE.to_string(), ">= 0");
        assert_eq!(Range::open(0.0, 0.5).to_string(), "in (0, 0.5)");
        assert_eq!(Range::new(0.0, true, 0.5, false).to_string(), "in (0, 0.5]");
        assert!(!Range::POSITIVE.contains(0.0) && Range::NON_NEGATIVE.contains(0.0));
        assert!(Range::closed(1.0, 4.0).contains(4.0) && !Range::open(0.0, 1.0).contains(1.0));
    }
}
