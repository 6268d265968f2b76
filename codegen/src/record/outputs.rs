//! The outputs of a recorded function, as types: the emitter derives the
//! layout of the generated code (return types, element names, nalgebra
//! constructors) from these, never from labels or positions.

use crate::recursions::Pose;
use crate::recursions::jacobian::Jacobian;
use crate::symbolic::{Expr, Id};

/// A dimension as the generated code spells it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dim {
    /// The number of joints, `DOF`.
    Dof,
    /// A fixed size.
    Fixed(usize),
}

impl Dim {
    /// Its value for an arm with `dof` joints.
    pub(crate) fn of(self, dof: usize) -> usize {
        match self {
            Dim::Dof => dof,
            Dim::Fixed(n) => n,
        }
    }
}

/// One output value and the graph ids of its elements.
#[derive(Clone, Debug)]
pub(crate) enum Value {
    /// A pose: the rotation's rows, then the position.
    Pose {
        /// Rotation, row-major.
        rotation: [[Id; 3]; 3],
        /// Position x, y, z.
        position: [Id; 3],
    },
    /// A matrix, row-major; its elements are named `<element>_<row>_<column>`.
    Matrix {
        /// Prefix of the element names.
        element: &'static str,
        /// Rows.
        rows: Dim,
        /// Columns.
        cols: Dim,
        /// The elements, row-major.
        ids: Vec<Id>,
    },
    /// A 6-vector; its elements are named `<element>_<k>`.
    Six {
        /// Prefix of the element names.
        element: &'static str,
        /// The elements.
        ids: [Id; 6],
    },
    /// Elements with names of their own (a control cycle's system, named by
    /// task component: `jacobian_rz_0`, `rhs_rz`).
    Labelled {
        /// The elements' names.
        names: Vec<String>,
        /// The elements.
        ids: Vec<Id>,
    },
    /// One element per joint, named `<element>_<joint>`.
    Joints {
        /// Prefix of the element names.
        element: &'static str,
        /// The elements, joint 1 first.
        ids: Vec<Id>,
    },
}

impl Value {
    /// A pose's value.
    pub(crate) fn pose(pose: &Pose<Expr>) -> Value {
        Value::Pose {
            rotation: pose.rotation.rows().map(|row| row.map(Expr::id)),
            position: pose.position.to_array().map(Expr::id),
        }
    }

    /// The 6 x n Jacobian.
    pub(crate) fn jacobian(j: &Jacobian<Expr>) -> Value {
        Value::Matrix {
            element: "jacobian",
            rows: Dim::Fixed(6),
            cols: Dim::Dof,
            ids: j.rows().concat().into_iter().map(Expr::id).collect(),
        }
    }

    /// An n x n joint-space matrix (rows).
    pub(crate) fn joint_matrix(element: &'static str, m: &[Vec<Expr>]) -> Value {
        Value::Matrix {
            element,
            rows: Dim::Dof,
            cols: Dim::Dof,
            ids: m.concat().into_iter().map(Expr::id).collect(),
        }
    }

    /// A 6-vector.
    pub(crate) fn six(element: &'static str, v: [Expr; 6]) -> Value {
        Value::Six {
            element,
            ids: v.map(Expr::id),
        }
    }

    /// Elements with the names given.
    pub(crate) fn labelled(names: Vec<String>, v: &[Expr]) -> Value {
        Value::Labelled {
            names,
            ids: v.iter().map(|x| x.id()).collect(),
        }
    }

    /// A vector with one element per joint.
    pub(crate) fn joints(element: &'static str, v: &[Expr]) -> Value {
        Value::Joints {
            element,
            ids: v.iter().map(|x| x.id()).collect(),
        }
    }

    /// The elements' ids, in layout order.
    pub(crate) fn ids(&self) -> Vec<Id> {
        match self {
            Value::Pose { rotation, position } => rotation.concat().into_iter().chain(*position).collect(),
            Value::Matrix { ids, .. } | Value::Labelled { ids, .. } | Value::Joints { ids, .. } => ids.clone(),
            Value::Six { ids, .. } => ids.to_vec(),
        }
    }

    /// The elements' names, in layout order (for the variables that hold them).
    pub(crate) fn element_names(&self, joints: &[String]) -> Vec<String> {
        const AXES: [&str; 3] = ["x", "y", "z"];
        match self {
            Value::Pose { .. } => (0..3)
                .flat_map(|r| (0..3).map(move |c| format!("rotation_{r}{c}")))
                .chain(AXES.iter().map(|a| format!("position_{a}")))
                .collect(),
            Value::Matrix {
                element, rows, cols, ..
            } => {
                let (rows, cols) = (rows.of(joints.len()), cols.of(joints.len()));
                (0..rows)
                    .flat_map(|r| (0..cols).map(move |c| format!("{element}_{r}_{c}")))
                    .collect()
            }
            Value::Six { element, .. } => (0..6).map(|k| format!("{element}_{k}")).collect(),
            Value::Labelled { names, .. } => names.clone(),
            Value::Joints { element, .. } => joints.iter().map(|j| format!("{element}_{j}")).collect(),
        }
    }

    /// The same value with every id mapped (after a pass rebuilt the graph).
    pub(crate) fn map_ids(&self, f: &mut impl FnMut(Id) -> Id) -> Value {
        match self {
            Value::Pose { rotation, position } => Value::Pose {
                rotation: rotation.map(|row| row.map(&mut *f)),
                position: position.map(&mut *f),
            },
            Value::Matrix {
                element,
                rows,
                cols,
                ids,
            } => Value::Matrix {
                element,
                rows: *rows,
                cols: *cols,
                ids: ids.iter().map(|&i| f(i)).collect(),
            },
            Value::Six { element, ids } => Value::Six {
                element,
                ids: ids.map(&mut *f),
            },
            Value::Labelled { names, ids } => Value::Labelled {
                names: names.clone(),
                ids: ids.iter().map(|&i| f(i)).collect(),
            },
            Value::Joints { element, ids } => Value::Joints {
                element,
                ids: ids.iter().map(|&i| f(i)).collect(),
            },
        }
    }
}

/// The linear system `J x = b` a control cycle hands to its numeric solve:
/// computed before the solve, whose solution `x` the rest of the body reads
/// as [`Input::Solution`](super::Input::Solution) leaves.
#[derive(Clone, Debug)]
pub(crate) struct System {
    /// `J`: the task rows, row-major.
    pub(crate) jacobian: Value,
    /// `b`, one element per task row.
    pub(crate) rhs: Value,
    /// The number of task rows.
    pub(crate) rows: usize,
    /// For a square `J` that is block lower triangular: solved block by block.
    pub(crate) blocks: Option<Blocks>,
}

/// A block lower-triangular system solved by blocks.
#[derive(Clone, Debug)]
pub(crate) struct Blocks {
    /// The diagonal blocks in the order they are solved.
    pub(crate) diagonal: Vec<DiagonalBlock>,
    /// The solution assembled in joint order ([`Input::Block`](super::Input::Block) leaves).
    pub(crate) x: Value,
    /// `|det J|`, the product of the blocks'.
    pub(crate) det: Value,
}

/// One diagonal block: its rows of `J` on its columns, and its right-hand
/// side less the columns of the blocks before it.
#[derive(Clone, Debug)]
pub(crate) struct DiagonalBlock {
    /// The block, row-major.
    pub(crate) jacobian: Value,
    /// Its right-hand side.
    pub(crate) rhs: Value,
    /// Its size.
    pub(crate) size: usize,
}

impl System {
    /// Its values, in layout order.
    fn values(&self) -> Vec<&Value> {
        let mut out = vec![&self.jacobian, &self.rhs];
        if let Some(b) = &self.blocks {
            out.extend(b.diagonal.iter().flat_map(|d| [&d.jacobian, &d.rhs]));
            out.extend([&b.x, &b.det]);
        }
        out
    }

    fn map_ids(&self, f: &mut impl FnMut(Id) -> Id) -> System {
        System {
            jacobian: self.jacobian.map_ids(f),
            rhs: self.rhs.map_ids(f),
            rows: self.rows,
            blocks: self.blocks.as_ref().map(|b| Blocks {
                diagonal: b
                    .diagonal
                    .iter()
                    .map(|d| DiagonalBlock {
                        jacobian: d.jacobian.map_ids(f),
                        rhs: d.rhs.map_ids(f),
                        size: d.size,
                    })
                    .collect(),
                x: b.x.map_ids(f),
                det: b.det.map_ids(f),
            }),
        }
    }
}

/// Every output of one function: one value, or the named fields of a struct;
/// and for a control cycle the system its solve is given.
#[derive(Clone, Debug)]
pub(crate) struct Outputs {
    /// `(field name, value)` in layout order; one unnamed value for a function
    /// that returns it directly.
    pub(crate) fields: Vec<(&'static str, Value)>,
    /// A control cycle's system (computed by the body like an output).
    pub(crate) system: Option<System>,
}

impl Outputs {
    /// A function that returns one value.
    pub(crate) fn one(value: Value) -> Outputs {
        Outputs::fields(vec![("", value)])
    }

    /// A function that returns a struct.
    pub(crate) fn fields(fields: Vec<(&'static str, Value)>) -> Outputs {
        Outputs { fields, system: None }
    }

    /// The values the body computes, in layout order: the fields, then the system.
    pub(crate) fn values(&self) -> impl Iterator<Item = &Value> {
        let system = self.system.iter().flat_map(System::values);
        self.fields.iter().map(|(_, v)| v).chain(system)
    }

    /// Every element id, in layout order (as [`Outputs::values`]).
    pub(crate) fn ids(&self) -> Vec<Id> {
        self.values().flat_map(Value::ids).collect()
    }

    /// The same outputs with every id mapped.
    pub(crate) fn map_ids(&self, mut f: impl FnMut(Id) -> Id) -> Outputs {
        Outputs {
            fields: self.fields.iter().map(|(n, v)| (*n, v.map_ids(&mut f))).collect(),
            system: self.system.as_ref().map(|s| s.map_ids(&mut f)),
        }
    }
}
