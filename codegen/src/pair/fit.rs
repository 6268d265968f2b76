//! Whether two arms fit a law: the same kinematics (the isomorphic laws),
//! and the task Jacobian at q = 0 (the task-space laws).

use crate::control::Task;
use crate::recursions::Model;
use crate::recursions::jacobian::jacobian;
use crate::recursions::kinematics::forward_kinematics;

/// How far apart two arms' forward kinematics may be and still count as the
/// same kinematics (m, and entries of the rotation matrix).
pub(super) const SAME_KINEMATICS: f64 = 1e-9;

/// Below this |det| of the task Jacobian an arm counts as singular.
pub(super) const SINGULAR: f64 = 1e-9;

/// The joint vectors the kinematics are compared at: zero and three fixed,
/// irregular vectors (joint values in rad or m).
fn probes(n: usize) -> Vec<Vec<f64>> {
    let mut out = vec![vec![0.0; n]];
    for k in 1..=3 {
        out.push((0..n).map(|i| 0.7 * (1.7 * k as f64 + 0.9 * i as f64).sin()).collect());
    }
    out
}

/// Where two arms of `n` joints each differ: the first probe whose tool
/// poses differ by more than [`SAME_KINEMATICS`], with the position and
/// rotation differences (max abs of the entries); `None` if they agree.
pub(super) fn kinematics_differ(a: &Model<f64>, b: &Model<f64>) -> Option<(Vec<f64>, f64, f64)> {
    let n = a.dof();
    for q in probes(n) {
        let (pa, pb) = (forward_kinematics(a, &q), forward_kinematics(b, &q));
        let (xa, xb) = (pa.position.to_array(), pb.position.to_array());
        let position = (0..3).map(|k| (xa[k] - xb[k]).abs()).fold(0.0, f64::max);
        let (ra, rb) = (pa.rotation.rows(), pb.rotation.rows());
        let rotation = (0..9)
            .map(|k| (ra[k / 3][k % 3] - rb[k / 3][k % 3]).abs())
            .fold(0.0, f64::max);
        let agree = position <= SAME_KINEMATICS && rotation <= SAME_KINEMATICS;
        // NaN compares false: a non-finite pose counts as different.
        if !agree {
            return Some((q, position, rotation));
        }
    }
    None
}

/// `det` of the task rows of the arm's Jacobian at q = 0 (square: as many
/// task components as joints).
pub(super) fn task_determinant(model: &Model<f64>, task: &Task) -> f64 {
    let rows = jacobian(model, &vec![0.0; model.dof()]).rows();
    let m: Vec<Vec<f64>> = task.rows().iter().map(|&r| rows[r].clone()).collect();
    determinant(m)
}

/// The determinant by elimination with partial pivoting (0 for an empty or
/// non-square matrix).
fn determinant(mut m: Vec<Vec<f64>>) -> f64 {
    let n = m.len();
    if n == 0 || m.iter().any(|row| row.len() != n) {
        return 0.0;
    }
    let mut det = 1.0;
    for c in 0..n {
        let Some(p) = (c..n).max_by(|&i, &j| m[i][c].abs().total_cmp(&m[j][c].abs())) else {
            return 0.0;
        };
        if m[p][c] == 0.0 {
            return 0.0;
        }
        if p != c {
            m.swap(p, c);
            det = -det;
        }
        det *= m[c][c];
        for r in c + 1..n {
            let f = m[r][c] / m[c][c];
            for k in c..n {
                m[r][k] -= f * m[c][k];
            }
        }
    }
    det
}

#[cfg(test)]
mod tests {
    use super::determinant;

    #[test]
    fn determinants() {
        assert_eq!(determinant(vec![vec![2.0]]), 2.0);
        assert_eq!(determinant(vec![vec![0.0, 1.0], vec![1.0, 0.0]]), -1.0);
        let m = vec![vec![1.0, 2.0, 3.0], vec![4.0, 5.0, 6.0], vec![7.0, 8.0, 10.0]];
        assert!((determinant(m) + 3.0).abs() < 1e-12);
        assert_eq!(determinant(vec![vec![1.0, 2.0], vec![2.0, 4.0]]), 0.0);
    }
}
