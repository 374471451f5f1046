//! The extension point of the formulation: [`ConstraintFamily`] and the ordered [`FamilySet`] that
//! formulates, decodes and encodes with it.
//!
//! A family owns everything about its constraints: the variables and rows it adds
//! ([`ConstraintFamily::add_to`]), the check that the fixed k = 0 data is representable by its rows
//! ([`ConstraintFamily::check_initial_data`], [`ConstraintFamily::check_initial_link`]), and its part
//! of turning a solution vector into a [`Plan`] and back ([`ConstraintFamily::decode`],
//! [`ConstraintFamily::encode`]). Every hook but `name` and `add_to` has a default that does nothing,
//! so a family that only adds rows implements two methods.

use std::collections::HashSet;
use std::fmt;
use std::sync::Arc;

use super::{
    chain, collision, cone, cost, dynamics, facing, heading, los, targets, EncodeError,
    Formulation, FormulationError, FormulationOptions, InitialState, Variables,
};
use crate::geometry::ConvexPolygon;
use crate::ir::{ModelBuilder, VarId};
use crate::plan::Plan;
use crate::scenario::Scenario;

/// What a family sees while it adds itself: the scenario, options, the builder and the shared variables.
pub struct FormulationContext<'a> {
    /// The validated scenario.
    pub scenario: &'a Scenario,
    /// Formulation options.
    pub options: &'a FormulationOptions,
    /// The model under construction.
    pub builder: &'a mut ModelBuilder,
    /// Shared variables created so far (complete for families added with [`FamilySet::with`], which
    /// run last).
    pub vars: &'a mut Variables,
    /// Obstacles grown by the padded body (computed once per formulation).
    pub grown_obstacles: &'a [ConvexPolygon],
}

/// What a family sees while it checks the fixed k = 0 data: the scenario, the options and, through
/// [`InitialCheck::link`], the per-link checks of every family of the set.
pub struct InitialCheck<'a> {
    /// The validated scenario.
    pub scenario: &'a Scenario,
    /// Formulation options (already validated).
    pub options: &'a FormulationOptions,
    /// The speeds the agents start with (at rest for a scenario; see [`InitialState`]).
    pub initial: &'a InitialState,
    families: &'a [Arc<dyn ConstraintFamily>],
}

impl InitialCheck<'_> {
    /// Whether every family of the set accepts the link `from → to` with the k = 0 poses
    /// ([`ConstraintFamily::check_initial_link`]); `Err` carries the first family's reason.
    pub fn link(&self, from: usize, to: usize) -> Result<(), String> {
        self.families
            .iter()
            .try_for_each(|f| f.check_initial_link(self, from, to))
    }
}

/// What a family sees while it decodes: the scenario, the formulation's variables and the solution.
pub struct DecodeContext<'a> {
    /// The scenario the formulation was built for.
    pub scenario: &'a Scenario,
    /// The options it was built with.
    pub options: &'a FormulationOptions,
    /// Its shared variables.
    pub vars: &'a Variables,
    /// The solution vector (one value per column; a missing entry reads as 0).
    pub x: &'a [f64],
}

impl DecodeContext<'_> {
    /// The value of column `id` in the solution (0 when the vector is too short).
    pub fn value(&self, id: VarId) -> f64 {
        self.x.get(id.0).copied().unwrap_or(0.0)
    }
}

/// A solution vector being written from a plan by the families' [`ConstraintFamily::encode`].
///
/// Columns no family sets keep 0 clamped to their bounds, except auxiliary binaries, which
/// [`Formulation::assign`] afterwards sets to 1 exactly where all the indicator rows they switch hold.
pub struct Assignment<'a> {
    /// The formulation's shared variables.
    pub vars: &'a Variables,
    x: Vec<f64>,
    set: HashSet<usize>,
}

impl<'a> Assignment<'a> {
    pub(super) fn new(vars: &'a Variables, x: Vec<f64>) -> Self {
        Assignment {
            vars,
            x,
            set: HashSet::new(),
        }
    }

    /// Sets column `id` to `value` (and marks it as set: it is not an auxiliary binary).
    pub fn set(&mut self, id: VarId, value: f64) {
        self.x[id.0] = value;
        self.set.insert(id.0);
    }

    /// Whether some family set column `j`.
    pub(super) fn is_set(&self, j: usize) -> bool {
        self.set.contains(&j)
    }

    pub(super) fn into_vec(self) -> Vec<f64> {
        self.x
    }

    pub(super) fn values_mut(&mut self) -> &mut [f64] {
        &mut self.x
    }

    pub(super) fn values(&self) -> &[f64] {
        &self.x
    }
}

/// A constraint family: adds its named, family-tagged variables and rows to the model, checks that
/// the fixed k = 0 data is representable, and decodes/encodes its part of a plan.
pub trait ConstraintFamily: Send + Sync {
    /// The family's name, used as its tag in the IR and in statistics, and by
    /// [`FamilySet::replace`] / [`FamilySet::without`].
    fn name(&self) -> &str;

    /// Adds the family's variables and rows.
    fn add_to(&self, ctx: &mut FormulationContext<'_>) -> Result<(), FormulationError>;

    /// Rejects fixed k = 0 data that this family's rows cannot represent, with the reason (the MILP
    /// would be infeasible for a reason no solver would report). Runs before any row is added, in
    /// the set's order. Default: accept.
    fn check_initial_data(&self, check: &InitialCheck<'_>) -> Result<(), FormulationError> {
        let _ = check;
        Ok(())
    }

    /// Whether this family's rows accept the link `from → to` between the k = 0 poses; `Err` says
    /// why not. The chain family combines these answers of every family ([`InitialCheck::link`])
    /// into its check that some chain exists at k = 0. Default: accept.
    fn check_initial_link(
        &self,
        check: &InitialCheck<'_>,
        from: usize,
        to: usize,
    ) -> Result<(), String> {
        let _ = (check, from, to);
        Ok(())
    }

    /// Writes this family's part of the plan decoded from a solution (in the set's order, into a
    /// plan that starts with no agents, no links, no visits and a zero objective). Default: nothing.
    fn decode(&self, ctx: &DecodeContext<'_>, plan: &mut Plan) {
        let _ = (ctx, plan);
    }

    /// Writes the columns this family owns for `plan` ([`Assignment::set`]). Auxiliary binaries
    /// need not be written: they are set from their indicator rows afterwards. Default: nothing.
    fn encode(&self, plan: &Plan, out: &mut Assignment<'_>) -> Result<(), EncodeError> {
        let _ = (plan, out);
        Ok(())
    }

    /// Whether the family creates shared [`Variables`] that other families, decoding or encoding
    /// index: such a family can be replaced ([`FamilySet::replace`]) but not removed
    /// ([`FamilySet::without`]). Default: `false`.
    fn required(&self) -> bool {
        false
    }
}

/// Why a [`FamilySet`] edit was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum FamilySetError {
    /// No family of that name is in the set.
    #[error("no constraint family `{name}` in the set; it has: {}", available.join(", "))]
    Unknown {
        /// The name given.
        name: String,
        /// The names in the set, in order.
        available: Vec<String>,
    },
    /// A family of that name is already in the set (names tag rows and variables in the IR).
    #[error("a constraint family `{name}` is already in the set")]
    Duplicate {
        /// The name given.
        name: String,
    },
    /// The family creates shared variables the others need; replace it instead.
    #[error("constraint family `{name}` creates shared variables the other families use; it can be replaced but not removed")]
    Required {
        /// The name given.
        name: String,
    },
}

/// The ordered constraint families a scenario is formulated with.
///
/// [`FamilySet::builtin`] is the paper's formulation (see the table in the [module docs](super));
/// [`FamilySet::replace`] swaps a family for a variant in the same position, [`FamilySet::without`]
/// switches one off and [`FamilySet::with`] appends a new one, which runs after every built-in family
/// and can use every shared variable. [`FamilySet::formulate`] builds the [`Formulation`], which keeps
/// the set for [`Formulation::decode`] and [`Formulation::encode`].
#[derive(Clone)]
pub struct FamilySet {
    families: Vec<Arc<dyn ConstraintFamily>>,
}

impl FamilySet {
    /// The built-in families, in the order they run.
    pub fn builtin() -> FamilySet {
        FamilySet {
            families: vec![
                Arc::new(dynamics::Dynamics),
                Arc::new(heading::HeadingIncrements),
                Arc::new(chain::ChainConnectivity),
                Arc::new(cone::LightConeFamily),
                Arc::new(los::LineOfSight),
                Arc::new(facing::NoFacing),
                Arc::new(collision::Collision),
                Arc::new(targets::Targets),
                Arc::new(cost::Cost),
            ],
        }
    }

    /// The names of the families, in the order they run.
    pub fn names(&self) -> Vec<&str> {
        self.families.iter().map(|f| f.name()).collect()
    }

    /// The families, in the order they run.
    pub fn iter(&self) -> impl Iterator<Item = &dyn ConstraintFamily> + '_ {
        self.families.iter().map(|f| f.as_ref())
    }

    fn position(&self, name: &str) -> Result<usize, FamilySetError> {
        self.families
            .iter()
            .position(|f| f.name() == name)
            .ok_or_else(|| FamilySetError::Unknown {
                name: name.to_string(),
                available: self.names().iter().map(|n| n.to_string()).collect(),
            })
    }

    fn check_unique(&self, name: &str, except: Option<usize>) -> Result<(), FamilySetError> {
        let clash = self
            .families
            .iter()
            .enumerate()
            .any(|(i, f)| Some(i) != except && f.name() == name);
        if clash {
            Err(FamilySetError::Duplicate {
                name: name.to_string(),
            })
        } else {
            Ok(())
        }
    }

    /// Appends `family`: it runs after the families already in the set.
    pub fn with(
        mut self,
        family: impl ConstraintFamily + 'static,
    ) -> Result<FamilySet, FamilySetError> {
        self.check_unique(family.name(), None)?;
        self.families.push(Arc::new(family));
        Ok(self)
    }

    /// Replaces the family called `name` by `family`, in the same position.
    pub fn replace(
        mut self,
        name: &str,
        family: impl ConstraintFamily + 'static,
    ) -> Result<FamilySet, FamilySetError> {
        let i = self.position(name)?;
        self.check_unique(family.name(), Some(i))?;
        self.families[i] = Arc::new(family);
        Ok(self)
    }

    /// Removes the family called `name` (refused for a [`ConstraintFamily::required`] family).
    pub fn without(mut self, name: &str) -> Result<FamilySet, FamilySetError> {
        let i = self.position(name)?;
        if self.families[i].required() {
            return Err(FamilySetError::Required {
                name: name.to_string(),
            });
        }
        self.families.remove(i);
        Ok(self)
    }

    /// Formulates `scenario` with these families: validates the options, runs every family's
    /// initial-data check, then adds every family in order. Every agent starts at rest.
    pub fn formulate(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
    ) -> Result<Formulation, FormulationError> {
        self.formulate_from(scenario, options, &InitialState::at_rest())
    }

    /// [`FamilySet::formulate`] from agents that start with the speeds of `initial` (their
    /// positions and headings are the scenario's): the formulation of a receding-horizon window.
    pub fn formulate_from(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
        initial: &InitialState,
    ) -> Result<Formulation, FormulationError> {
        options.validate()?;
        let check = InitialCheck {
            scenario,
            options,
            initial,
            families: &self.families,
        };
        for family in &self.families {
            family.check_initial_data(&check)?;
        }
        self.build(scenario, options, initial)
    }

    /// Builds the model of every family without the k = 0 checks (the size probes of
    /// [`FamilySet::estimate_size`] run it on sub-scenarios whose initial chain may be broken).
    pub(super) fn build(
        &self,
        scenario: &Scenario,
        options: &FormulationOptions,
        initial: &InitialState,
    ) -> Result<Formulation, FormulationError> {
        let mut builder = ModelBuilder::new(scenario.name.clone());
        let mut vars = Variables {
            n_agents: scenario.n_agents(),
            steps: scenario.params.max_horizon,
            initial_speed: (0..scenario.n_agents()).map(|i| initial.speed(i)).collect(),
            ..Variables::default()
        };
        let grown = scenario.grown_obstacles();
        for family in &self.families {
            let mut ctx = FormulationContext {
                scenario,
                options,
                builder: &mut builder,
                vars: &mut vars,
                grown_obstacles: &grown,
            };
            family.add_to(&mut ctx)?;
        }
        let model = builder.build()?;
        Ok(Formulation {
            model,
            vars,
            options: *options,
            families: self.clone(),
        })
    }
}

impl Default for FamilySet {
    /// [`FamilySet::builtin`].
    fn default() -> Self {
        FamilySet::builtin()
    }
}

impl fmt::Debug for FamilySet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_list().entries(self.names()).finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Named(&'static str);
    impl ConstraintFamily for Named {
        fn name(&self) -> &str {
            self.0
        }
        fn add_to(&self, _: &mut FormulationContext<'_>) -> Result<(), FormulationError> {
            Ok(())
        }
    }

    #[test]
    fn edits_keep_the_order_and_refuse_bad_names() {
        let set = FamilySet::builtin()
            .replace("collision", Named("wide_collision"))
            .and_then(|s| s.without("no_facing"))
            .and_then(|s| s.with(Named("extra")))
            .expect("valid edits");
        assert_eq!(
            set.names(),
            [
                "dynamics",
                "heading_increments",
                "chain_connectivity",
                "light_cone",
                "line_of_sight",
                "wide_collision",
                "targets",
                "cost",
                "extra"
            ]
        );
        let unknown = FamilySet::builtin().without("colision").unwrap_err();
        assert!(unknown
            .to_string()
            .contains("no constraint family `colision`"));
        assert!(unknown.to_string().contains("dynamics, heading_increments"));
        assert_eq!(
            FamilySet::builtin().with(Named("targets")).unwrap_err(),
            FamilySetError::Duplicate {
                name: "targets".into()
            }
        );
        assert_eq!(
            FamilySet::builtin()
                .replace("collision", Named("cost"))
                .unwrap_err(),
            FamilySetError::Duplicate {
                name: "cost".into()
            }
        );
        for name in [
            "dynamics",
            "heading_increments",
            "chain_connectivity",
            "targets",
            "cost",
        ] {
            assert_eq!(
                FamilySet::builtin().without(name).unwrap_err(),
                FamilySetError::Required { name: name.into() }
            );
        }
        assert!(FamilySet::builtin()
            .replace("dynamics", Named("dynamics"))
            .is_ok());
        assert_eq!(
            format!("{:?}", FamilySet::builtin().names()[0]),
            "\"dynamics\""
        );
    }
}
