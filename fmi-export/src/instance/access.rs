//! `fmi2Get*` / `fmi2Set*`: the causality and variability rules of FMI 2.0 on the value store.

use super::{Instance, Slot, Status};
use crate::model::Model;
use crate::rules::Mode;
use crate::values::Values;
use crate::variable::{Causality, VarType, Variability};

impl<M: Model> Instance<M> {
    /// The facts about `vr` that get/set need, copied so that no call allocates.
    fn lookup(&mut self, f: &str, vr: u32, ty: VarType) -> Result<Slot, Status> {
        match self.table.get(vr) {
            Some(v) if v.var_type() == ty => Ok(Slot {
                slot: v.slot,
                causality: v.causality,
                variability: v.variability,
                range: v.range,
            }),
            Some(v) => {
                let msg = format!(
                    "{f}: value reference {vr} is {} `{}`, not a {}",
                    v.var_type().as_str(),
                    v.name,
                    ty.as_str()
                );
                Err(self.error(&msg))
            }
            None => Err(self.error(&format!("{f}: unknown value reference {vr}"))),
        }
    }

    fn var_name(&self, vr: u32) -> &str {
        self.table.get(vr).map_or("?", |v| v.name.as_str())
    }

    /// Checks that variable `v` may be set in the current state.
    fn settable(&mut self, f: &str, vr: u32, v: &Slot) -> Result<(), Status> {
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => match self.state.mode {
                Mode::Instantiated | Mode::InitializationMode => true,
                _ => v.variability == Variability::Tunable,
            },
            _ => false,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Parameter => {
                "a fixed parameter and can only be set before initialization ends"
            }
            Causality::Output => "an output and cannot be set",
            Causality::CalculatedParameter => "a calculated parameter and cannot be set",
            _ => "a local variable and cannot be set",
        };
        let msg = format!("{f}: variable {} (vr {vr}) is {why}", self.var_name(vr));
        Err(self.error(&msg))
    }

    fn before_get(&mut self, f: &str, n: usize) -> Result<(), Status> {
        if !self.allowed(f) {
            return Err(Status::Error);
        }
        if n == 0 {
            return Ok(());
        }
        match self.update(f) {
            s if s <= Status::Warning => Ok(()),
            s => Err(s),
        }
    }

    fn after_set(&mut self) {
        self.state.dirty = true;
        if matches!(
            self.state.mode,
            Mode::Instantiated | Mode::InitializationMode
        ) {
            self.state.needs_init = true;
        }
    }

    /// Reads the values of `vrs` (all of type `ty`) through `load`.
    fn get_values<O>(
        &mut self,
        f: &str,
        ty: VarType,
        vrs: &[u32],
        out: &mut [O],
        load: impl Fn(&Values, usize) -> O,
    ) -> Status {
        if let Err(s) = self.before_get(f, vrs.len()) {
            return s;
        }
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            match self.lookup(f, *vr, ty) {
                Ok(v) => *o = load(&self.state.values, v.slot),
                Err(s) => return s,
            }
        }
        Status::Ok
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get_values("fmi2GetReal", VarType::Real, vrs, out, |v, i| v.real[i])
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get_values("fmi2GetInteger", VarType::Integer, vrs, out, |v, i| {
            v.integer[i]
        })
    }

    /// `fmi2GetBoolean`, into `bool` or the C layer's `fmi2Boolean`.
    pub fn get_boolean<B: From<bool>>(&mut self, vrs: &[u32], out: &mut [B]) -> Status {
        let load = |v: &Values, i: usize| B::from(v.boolean[i]);
        self.get_values("fmi2GetBoolean", VarType::Boolean, vrs, out, load)
    }

    /// `fmi2GetString`: the values, borrowed until the next call on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<&str>, Status> {
        let f = "fmi2GetString";
        self.before_get(f, vrs.len())?;
        let mut slots = Vec::with_capacity(vrs.len());
        for vr in vrs {
            slots.push(self.lookup(f, *vr, VarType::String)?.slot);
        }
        Ok(slots
            .into_iter()
            .map(|s| self.state.values.string[s].as_str())
            .collect())
    }

    /// Checks every (vr, value) pair with `check`, then stores them all with `store`: a refused
    /// call changes nothing.
    fn set_values<S: Copy>(
        &mut self,
        f: &str,
        ty: VarType,
        (vrs, vals): (&[u32], &[S]),
        check: impl Fn(S, &Slot) -> Result<(), String>,
        store: impl Fn(&mut Values, usize, S),
    ) -> Status {
        if !self.allowed(f) {
            return Status::Error;
        }
        for (vr, x) in vrs.iter().zip(vals) {
            let v = match self.lookup(f, *vr, ty) {
                Ok(v) => v,
                Err(s) => return s,
            };
            if let Err(s) = self.settable(f, *vr, &v) {
                return s;
            }
            if let Err(why) = check(*x, &v) {
                let msg = format!("{f}: {} = {why}", self.var_name(*vr));
                return self.error(&msg);
            }
        }
        for (vr, x) in vrs.iter().zip(vals) {
            if let Some(v) = self.table.get(*vr) {
                store(&mut self.state.values, v.slot, *x);
            }
        }
        self.after_set();
        Status::Ok
    }

    /// `fmi2SetReal`: refuses non-finite values and values outside a declared range.
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let check = |x: f64, v: &Slot| match v.range {
            _ if !x.is_finite() => Err(format!("{x} is not a finite number")),
            Some((lo, hi)) if !(lo..=hi).contains(&x) => {
                Err(format!("{x} is outside its range [{lo}, {hi}]"))
            }
            _ => Ok(()),
        };
        let store = |v: &mut Values, i: usize, x: f64| v.real[i] = x;
        self.set_values("fmi2SetReal", VarType::Real, (vrs, vals), check, store)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        let store = |v: &mut Values, i: usize, x: i32| v.integer[i] = x;
        self.set_values(
            "fmi2SetInteger",
            VarType::Integer,
            (vrs, vals),
            |_, _| Ok(()),
            store,
        )
    }

    /// `fmi2SetBoolean`, from `bool` or the C layer's `fmi2Boolean` (non-zero is true).
    pub fn set_boolean<B: Copy + Into<i64>>(&mut self, vrs: &[u32], vals: &[B]) -> Status {
        let store = |v: &mut Values, i: usize, x: B| v.boolean[i] = x.into() != 0;
        self.set_values(
            "fmi2SetBoolean",
            VarType::Boolean,
            (vrs, vals),
            |_, _| Ok(()),
            store,
        )
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], vals: &[&str]) -> Status {
        let store = |v: &mut Values, i: usize, x: &str| {
            v.string[i].clear();
            v.string[i].push_str(x);
        };
        self.set_values(
            "fmi2SetString",
            VarType::String,
            (vrs, vals),
            |_, _| Ok(()),
            store,
        )
    }
}
