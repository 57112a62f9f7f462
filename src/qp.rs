//! Dense strictly convex quadratic programs by the dual active-set method of Goldfarb and
//! Idnani (1983): minimize 1/2 x'Hx + c'x subject to equalities a'x = b, inequalities
//! a'x >= b and bounds lower <= x <= upper, H symmetric positive definite.
//!
//! The SQP's QPs (`sqp.rs`) are small and dense: 13 to 61 variables, a few hundred rows. The
//! method starts from the unconstrained minimum -H^-1 c and adds violated constraints one at
//! a time, each step keeping the multipliers of the active set non-negative (dual
//! feasibility) and dropping a constraint whose multiplier would turn negative; the primal
//! iterate becomes feasible only at the end, so no feasible start (no phase 1) is needed and
//! an infeasible problem is recognised when a violated constraint cannot be added (no primal
//! direction and no multiplier left to trade). The factors are those of the method: H = L L',
//! J = L^-T, kept as J Q with J'N = [R; 0] for the active normals N, updated by Givens
//! rotations: O(n^2) per added or dropped constraint.
//!
//! Warm start: the method may add any violated constraint; given the active set of a
//! previous, similar problem (the SQP's last iteration), it adds the violated ones of that
//! set first. The solution is the same (a strictly convex QP has one); only the path to it,
//! and so its length, changes.
//!
//! Each general row is scaled to unit norm inside the solver, so its tolerance is a distance
//! in x; bounds are unit normals handled without a row of their own.

use nalgebra::DMatrix;

/// A constraint of a [`Qp`]: its kind and index.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Constraint {
    /// `eq[i]`: a'x = b.
    Eq(usize),
    /// `ineq[i]`: a'x >= b.
    Ineq(usize),
    /// x[i] >= lower[i].
    Lower(usize),
    /// x[i] <= upper[i].
    Upper(usize),
}

impl std::fmt::Display for Constraint {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Self::Eq(i) => write!(f, "equality {i}"),
            Self::Ineq(i) => write!(f, "inequality {i}"),
            Self::Lower(i) => write!(f, "lower bound of x[{i}]"),
            Self::Upper(i) => write!(f, "upper bound of x[{i}]"),
        }
    }
}

/// A row: a'x (=, >=) b.
#[derive(Clone, Copy, Debug)]
pub struct Row<'a> {
    pub a: &'a [f64],
    pub b: f64,
}

/// The problem: minimize 1/2 x'Hx + c'x subject to the rows and bounds (a bound may be
/// infinite).
#[derive(Clone, Copy, Debug)]
pub struct Qp<'a> {
    pub hessian: &'a DMatrix<f64>,
    pub linear: &'a [f64],
    pub eq: &'a [Row<'a>],
    pub ineq: &'a [Row<'a>],
    pub lower: &'a [f64],
    pub upper: &'a [f64],
}

#[derive(Clone, Debug, PartialEq)]
pub enum QpError {
    /// Sizes that do not match or values that are not numbers: the message names them.
    Input(String),
    /// H is not (numerically) positive definite.
    NotConvex,
    /// No x meets every constraint: this one cannot be met with those active then.
    Infeasible(Constraint),
    /// Still not optimal after this many active-set changes (degenerate constraints).
    IterationLimit(usize),
}

impl std::fmt::Display for QpError {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        match self {
            Self::Input(what) => write!(f, "QP input: {what}"),
            Self::NotConvex => write!(
                f,
                "QP: the Hessian is not positive definite (its Cholesky factorization failed)"
            ),
            Self::Infeasible(c) => write!(
                f,
                "QP infeasible: the {c} cannot be met together with the constraints active"
            ),
            Self::IterationLimit(k) => write!(
                f,
                "QP: no optimum after {k} active-set changes (degenerate constraints?)"
            ),
        }
    }
}

impl std::error::Error for QpError {}

/// The optimum and its multipliers (H x + c = sum of multiplier times normal over the
/// constraints, bounds with normal +e_i for lower and -e_i for upper; inequality and bound
/// multipliers are >= 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    pub x: Vec<f64>,
    /// 1/2 x'Hx + c'x.
    pub objective: f64,
    pub eq: Vec<f64>,
    pub ineq: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// The constraints active at the optimum, in the order they were added (the equalities
    /// first): the warm start of a next, similar problem.
    pub active: Vec<Constraint>,
    /// Constraints added and dropped on the way.
    pub iterations: usize,
}

/// Relative size under which the part of a new normal outside the span of the active ones
/// counts as zero (the new constraint is then linearly dependent on them).
const DEPENDENT: f64 = 1e-11;
/// A (unit-normal) row counts as violated when a'x - b < -FEASIBLE (1 + |b|).
const FEASIBLE: f64 = 1e-12;

/// Internal numbering: eq rows, then ineq rows, then lower bounds, then upper bounds.
struct Rows {
    n: usize,
    n_eq: usize,
    n_ineq: usize,
    /// Unit-norm general rows (eq then ineq), row-major, and their right-hand sides.
    a: Vec<f64>,
    b: Vec<f64>,
    /// The norm each general row was divided by (0: the row was empty and is skipped).
    norm: Vec<f64>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

impl Rows {
    fn count(&self) -> usize {
        self.n_eq + self.n_ineq + 2 * self.n
    }

    fn id(&self, c: Constraint) -> Option<usize> {
        let (e, m, n) = (self.n_eq, self.n_ineq, self.n);
        match c {
            Constraint::Eq(i) if i < e => Some(i),
            Constraint::Ineq(i) if i < m => Some(e + i),
            Constraint::Lower(i) if i < n => Some(e + m + i),
            Constraint::Upper(i) if i < n => Some(e + m + n + i),
            _ => None,
        }
    }

    fn constraint(&self, k: usize) -> Constraint {
        let (e, m, n) = (self.n_eq, self.n_ineq, self.n);
        if k < e {
            Constraint::Eq(k)
        } else if k < e + m {
            Constraint::Ineq(k - e)
        } else if k < e + m + n {
            Constraint::Lower(k - e - m)
        } else {
            Constraint::Upper(k - e - m - n)
        }
    }

    /// Whether constraint k can ever be violated (an infinite bound or an empty row cannot).
    fn present(&self, k: usize) -> bool {
        let (g, n) = (self.n_eq + self.n_ineq, self.n);
        if k < g {
            self.norm[k] > 0.0
        } else if k < g + n {
            self.lower[k - g] > f64::NEG_INFINITY
        } else {
            self.upper[k - g - n] < f64::INFINITY
        }
    }

    /// The slack n'x - b of constraint k in its unit-normal form (negative when violated).
    fn slack(&self, k: usize, x: &[f64]) -> f64 {
        let (g, n) = (self.n_eq + self.n_ineq, self.n);
        if k < g {
            let row = &self.a[k * n..(k + 1) * n];
            row.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() - self.b[k]
        } else if k < g + n {
            x[k - g] - self.lower[k - g]
        } else {
            self.upper[k - g - n] - x[k - g - n]
        }
    }

    /// The slack's tolerance.
    fn tolerance(&self, k: usize) -> f64 {
        let (g, n) = (self.n_eq + self.n_ineq, self.n);
        let b = if k < g {
            self.b[k]
        } else if k < g + n {
            self.lower[k - g]
        } else {
            self.upper[k - g - n]
        };
        FEASIBLE * (1.0 + b.abs())
    }

    /// d = J' n_k (J column-major, n x n).
    fn times_j(&self, k: usize, j: &[f64], d: &mut [f64]) {
        let (g, n) = (self.n_eq + self.n_ineq, self.n);
        if k < g {
            let row = &self.a[k * n..(k + 1) * n];
            for (col, d) in j.chunks_exact(n).zip(d.iter_mut()) {
                *d = col.iter().zip(row).map(|(a, b)| a * b).sum();
            }
        } else {
            let (i, sign) = if k < g + n {
                (k - g, 1.0)
            } else {
                (k - g - n, -1.0)
            };
            for (col, d) in j.chunks_exact(n).zip(d.iter_mut()) {
                *d = sign * col[i];
            }
        }
    }

    /// n_k . v
    fn dot(&self, k: usize, v: &[f64]) -> f64 {
        let (g, n) = (self.n_eq + self.n_ineq, self.n);
        if k < g {
            let row = &self.a[k * n..(k + 1) * n];
            row.iter().zip(v).map(|(a, b)| a * b).sum()
        } else if k < g + n {
            v[k - g]
        } else {
            -v[k - g - n]
        }
    }
}

fn check(qp: &Qp) -> Result<usize, QpError> {
    let n = qp.linear.len();
    let bad = |what: String| Err(QpError::Input(what));
    if n == 0 {
        return bad("no variables (the linear term is empty)".into());
    }
    if qp.hessian.nrows() != n || qp.hessian.ncols() != n {
        return bad(format!(
            "the Hessian is {} x {}, the linear term has {n} entries",
            qp.hessian.nrows(),
            qp.hessian.ncols()
        ));
    }
    if qp.lower.len() != n || qp.upper.len() != n {
        return bad(format!(
            "{n} variables but {} lower and {} upper bounds",
            qp.lower.len(),
            qp.upper.len()
        ));
    }
    if let Some(k) = qp.hessian.iter().position(|h| !h.is_finite()) {
        return bad(format!(
            "Hessian entry ({}, {}) is {}: must be finite",
            k % n,
            k / n,
            qp.hessian[k]
        ));
    }
    if let Some(i) = qp.linear.iter().position(|c| !c.is_finite()) {
        return bad(format!("linear[{i}] is {}: must be finite", qp.linear[i]));
    }
    for (kind, rows) in [("eq", qp.eq), ("ineq", qp.ineq)] {
        for (k, r) in rows.iter().enumerate() {
            if r.a.len() != n {
                return bad(format!("{kind}[{k}] has {} entries, not {n}", r.a.len()));
            }
            if let Some(j) = r.a.iter().position(|a| !a.is_finite()) {
                return bad(format!("{kind}[{k}].a[{j}] is {}: must be finite", r.a[j]));
            }
            if !r.b.is_finite() {
                return bad(format!("{kind}[{k}].b is {}: must be finite", r.b));
            }
        }
    }
    for i in 0..n {
        let (lo, hi) = (qp.lower[i], qp.upper[i]);
        if lo.is_nan() || hi.is_nan() || lo == f64::INFINITY || hi == f64::NEG_INFINITY {
            return bad(format!(
                "the bounds of x[{i}] are [{lo}, {hi}]: each must be a number, lower below \
                 +inf and upper above -inf"
            ));
        }
        if lo > hi {
            return bad(format!(
                "the bounds of x[{i}] are [{lo}, {hi}]: lower must not exceed upper"
            ));
        }
    }
    Ok(n)
}

/// The factors of the active set: J (column-major n x n) and R (column-major, upper
/// triangular in its first q columns), J'N = [R; 0].
struct Factors {
    n: usize,
    j: Vec<f64>,
    r: Vec<f64>,
    q: usize,
}

impl Factors {
    /// Givens rotation of columns a and b of J: (J_a, J_b) <- (c J_a + s J_b, c J_b - s J_a).
    fn rotate_j(&mut self, a: usize, b: usize, c: f64, s: f64) {
        let n = self.n;
        let (lo, hi) = self.j.split_at_mut(b * n);
        let ja = &mut lo[a * n..(a + 1) * n];
        let jb = &mut hi[..n];
        for (x, y) in ja.iter_mut().zip(jb.iter_mut()) {
            let (u, v) = (*x, *y);
            *x = c * u + s * v;
            *y = c * v - s * u;
        }
    }

    /// Add the constraint whose d = J' n is given: rotate d's tail into d[q], R gets the
    /// column d[..=q]. False if the normal is (numerically) in the span of the active ones.
    fn add(&mut self, d: &mut [f64]) -> bool {
        let (n, q) = (self.n, self.q);
        // One Householder reflection of J's columns q.. takes d's tail onto d[q]: P d_tail
        // = alpha e_1 with P = I - 2 v v' / v'v, v = d_tail - alpha e_1, and J's columns
        // q.. become J P (two passes over them, where rotations of pairs take three).
        let tail = &d[q..];
        let norm = tail.iter().map(|x| x * x).sum::<f64>().sqrt();
        let scale = d.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if norm <= DEPENDENT * scale {
            return false;
        }
        if tail[1..].iter().any(|x| *x != 0.0) {
            let alpha = if tail[0] > 0.0 { -norm } else { norm };
            let mut v = tail.to_vec();
            v[0] -= alpha;
            let vv: f64 = v.iter().map(|x| x * x).sum();
            let tau = 2.0 / vv;
            // w = J[:, q..] v, then J[:, q..] -= tau w v'.
            let mut w = vec![0.0; n];
            for (col, vk) in self.j[q * n..].chunks_exact(n).zip(&v) {
                for (w, j) in w.iter_mut().zip(col) {
                    *w += vk * j;
                }
            }
            for (col, vk) in self.j[q * n..].chunks_exact_mut(n).zip(&v) {
                let f = tau * vk;
                for (j, w) in col.iter_mut().zip(&w) {
                    *j -= f * w;
                }
            }
            d[q] = alpha;
            d[q + 1..].iter_mut().for_each(|x| *x = 0.0);
        }
        self.r[q * n..q * n + q + 1].copy_from_slice(&d[..=q]);
        self.q += 1;
        true
    }

    /// Drop the active constraint at position l: remove R's column l and rotate R back to
    /// triangular (rows l.., with the same rotations on J's columns).
    fn drop(&mut self, l: usize) {
        let (n, q) = (self.n, self.q);
        self.r.copy_within((l + 1) * n..q * n, l * n);
        for k in l..q - 1 {
            let (a, b) = (self.r[k * n + k], self.r[k * n + k + 1]);
            let h = (a * a + b * b).sqrt();
            if h == 0.0 {
                continue;
            }
            let (c, s) = (a / h, b / h);
            for col in k..q - 1 {
                let (u, v) = (self.r[col * n + k], self.r[col * n + k + 1]);
                self.r[col * n + k] = c * u + s * v;
                self.r[col * n + k + 1] = c * v - s * u;
            }
            self.r[k * n + k + 1] = 0.0;
            self.rotate_j(k, k + 1, c, s);
        }
        self.q -= 1;
    }

    /// z = J[:, q..] d[q..] (the primal direction) and r = R^-1 d[..q] (the dual one).
    fn directions(&self, d: &[f64], z: &mut [f64], r: &mut [f64]) {
        let (n, q) = (self.n, self.q);
        z.iter_mut().for_each(|z| *z = 0.0);
        for (col, dk) in self.j.chunks_exact(n).zip(d).skip(q) {
            if *dk != 0.0 {
                for (z, j) in z.iter_mut().zip(col) {
                    *z += dk * j;
                }
            }
        }
        for i in (0..q).rev() {
            let later: f64 = (i + 1..q).map(|k| self.r[k * n + i] * r[k]).sum();
            r[i] = (d[i] - later) / self.r[i * n + i];
        }
    }
}

/// Solve `qp`, adding the violated constraints of `warm` (a previous optimum's active set)
/// first. Entries of `warm` that do not exist in `qp` are ignored.
///
/// Where `warm` holds the bounds of many variables (a quarter or more of them, in a problem
/// of [`REDUCE_FROM`] variables or more), their variables are first fixed there and the
/// smaller QP of the others solved ([`solve_reduced`]): the factorization costs the cube of
/// the variables, and each constraint added their square (the free formulation's QPs have
/// about 30 of their 61 at a bound, each added one by one otherwise). That is the optimum
/// when the fixed bounds' multipliers come out non-negative (the KKT conditions of a
/// strictly convex QP, so the same solution as the whole problem's); the bounds whose
/// multipliers do not are released and the smaller QP solved again, at most [`RELEASES`]
/// times before the whole problem is solved instead.
pub fn solve(qp: &Qp, warm: &[Constraint]) -> Result<Solution, QpError> {
    let n = check(qp)?;
    let mut fixed: Vec<Option<Constraint>> = vec![None; n];
    for &c in warm {
        match c {
            Constraint::Lower(i) if i < n && qp.lower[i].is_finite() => fixed[i] = Some(c),
            Constraint::Upper(i) if i < n && qp.upper[i].is_finite() => fixed[i] = Some(c),
            _ => {}
        }
    }
    let mut extra_iterations = 0;
    for _ in 0..RELEASES {
        let count = fixed.iter().flatten().count();
        if n < REDUCE_FROM || count < n / 4 || count == n {
            break;
        }
        match solve_reduced(qp, &fixed, warm) {
            Ok(Reduced::Optimal(mut sol)) => {
                sol.iterations += extra_iterations;
                return Ok(sol);
            }
            Ok(Reduced::Release(release, iterations)) => {
                extra_iterations += iterations;
                for i in release {
                    fixed[i] = None;
                }
            }
            // (Infeasible with those bounds fixed, say: the whole problem decides.)
            Err(_) => break,
        }
    }
    let mut sol = solve_dense(qp, warm)?;
    sol.iterations += extra_iterations;
    Ok(sol)
}

/// How many times [`solve`] releases bounds of its warm start before it solves the whole
/// problem.
const RELEASES: usize = 3;
/// The fewest variables for which [`solve`] fixes its warm start's bounds first: below, the
/// whole problem is cheap, and the paper's 13-variable QPs under `--max-g-load 20` released
/// their warm bounds more often than not (the trust region's bounds move between iterations).
const REDUCE_FROM: usize = 32;

/// What the QP with some variables fixed at a bound gave.
enum Reduced {
    /// The whole problem's optimum.
    Optimal(Solution),
    /// The fixed bounds whose multipliers came out negative, and the active-set changes
    /// that took.
    Release(Vec<usize>, usize),
}

/// `qp` with each variable `i` whose `fixed[i]` is a bound held there: the QP of the other
/// variables (H's principal block, the linear term and the rows moved by the fixed values),
/// solved by [`solve_dense`], and the multipliers of the fixed bounds from the whole
/// problem's Lagrangian gradient at its solution.
fn solve_reduced(
    qp: &Qp,
    fixed: &[Option<Constraint>],
    warm: &[Constraint],
) -> Result<Reduced, QpError> {
    let n = fixed.len();
    let value = |i: usize| match fixed[i] {
        Some(Constraint::Lower(_)) => Some(qp.lower[i]),
        Some(Constraint::Upper(_)) => Some(qp.upper[i]),
        _ => None,
    };
    let free: Vec<usize> = (0..n).filter(|&i| fixed[i].is_none()).collect();
    // The index of each free variable in the smaller problem.
    let mut slot = vec![usize::MAX; n];
    for (k, &i) in free.iter().enumerate() {
        slot[i] = k;
    }
    let x_fixed: Vec<f64> = (0..n).map(|i| value(i).unwrap_or(0.0)).collect();
    let h = qp.hessian;
    let hessian = DMatrix::from_fn(free.len(), free.len(), |a, b| h[(free[a], free[b])]);
    let linear: Vec<f64> = free
        .iter()
        .map(|&i| qp.linear[i] + (0..n).map(|j| h[(i, j)] * x_fixed[j]).sum::<f64>())
        .collect();
    let restrict = |rows: &[Row]| -> Vec<(Vec<f64>, f64)> {
        rows.iter()
            .map(|r| {
                let moved: f64 = r.a.iter().zip(&x_fixed).map(|(a, x)| a * x).sum();
                (free.iter().map(|&i| r.a[i]).collect(), r.b - moved)
            })
            .collect()
    };
    let (eq, ineq) = (restrict(qp.eq), restrict(qp.ineq));
    fn as_rows(rows: &[(Vec<f64>, f64)]) -> Vec<Row<'_>> {
        rows.iter().map(|(a, b)| Row { a, b: *b }).collect()
    }
    let (eq_rows, ineq_rows) = (as_rows(&eq), as_rows(&ineq));
    let lower: Vec<f64> = free.iter().map(|&i| qp.lower[i]).collect();
    let upper: Vec<f64> = free.iter().map(|&i| qp.upper[i]).collect();
    let warm_free: Vec<Constraint> = warm
        .iter()
        .filter_map(|&c| match c {
            Constraint::Lower(i) if i < n => {
                (slot[i] != usize::MAX).then(|| Constraint::Lower(slot[i]))
            }
            Constraint::Upper(i) if i < n => {
                (slot[i] != usize::MAX).then(|| Constraint::Upper(slot[i]))
            }
            Constraint::Lower(_) | Constraint::Upper(_) => None,
            other => Some(other),
        })
        .collect();
    let small = solve_dense(
        &Qp {
            hessian: &hessian,
            linear: &linear,
            eq: &eq_rows,
            ineq: &ineq_rows,
            lower: &lower,
            upper: &upper,
        },
        &warm_free,
    )?;
    let mut x = x_fixed;
    for (k, &i) in free.iter().enumerate() {
        x[i] = small.x[k];
    }
    // The Lagrangian's gradient, H x + c - sum of row multipliers times normals: at a fixed
    // variable it is its bound's multiplier (+ for a lower bound, - for an upper one).
    let hx = h * nalgebra::DVector::from_column_slice(&x);
    let mut gradient: Vec<f64> = hx.iter().zip(qp.linear).map(|(h, c)| h + c).collect();
    for (rows, multipliers) in [(qp.eq, &small.eq), (qp.ineq, &small.ineq)] {
        for (row, m) in rows.iter().zip(multipliers) {
            if *m != 0.0 {
                for (g, a) in gradient.iter_mut().zip(row.a) {
                    *g -= m * a;
                }
            }
        }
    }
    let scale = 1.0
        + hx.iter()
            .chain(qp.linear)
            .fold(0.0_f64, |m, v| m.max(v.abs()));
    let negative = -1e-10 * scale;
    let (mut lower_m, mut upper_m) = (vec![0.0; n], vec![0.0; n]);
    let mut release = Vec::new();
    for i in 0..n {
        let multiplier = match fixed[i] {
            Some(Constraint::Lower(_)) => gradient[i],
            Some(Constraint::Upper(_)) => -gradient[i],
            _ => continue,
        };
        if multiplier < negative {
            release.push(i);
        }
        match fixed[i] {
            Some(Constraint::Lower(_)) => lower_m[i] = multiplier.max(0.0),
            _ => upper_m[i] = multiplier.max(0.0),
        }
    }
    if !release.is_empty() {
        return Ok(Reduced::Release(release, small.iterations));
    }
    for (k, &i) in free.iter().enumerate() {
        lower_m[i] = small.lower[k];
        upper_m[i] = small.upper[k];
    }
    let mut active: Vec<Constraint> = small
        .active
        .iter()
        .map(|&c| match c {
            Constraint::Lower(k) => Constraint::Lower(free[k]),
            Constraint::Upper(k) => Constraint::Upper(free[k]),
            other => other,
        })
        .collect();
    active.extend(fixed.iter().flatten());
    let objective = x
        .iter()
        .zip(hx.iter().zip(qp.linear))
        .map(|(x, (h, c))| x * (0.5 * h + c))
        .sum();
    Ok(Reduced::Optimal(Solution {
        x,
        objective,
        eq: small.eq,
        ineq: small.ineq,
        lower: lower_m,
        upper: upper_m,
        active,
        iterations: small.iterations,
    }))
}

/// [`solve`] on the whole problem (`qp` checked).
fn solve_dense(qp: &Qp, warm: &[Constraint]) -> Result<Solution, QpError> {
    let n = qp.linear.len();
    let chol = nalgebra::Cholesky::new(qp.hessian.clone()).ok_or(QpError::NotConvex)?;
    let l = chol.l();
    // Refuse a factor so ill-conditioned that the inverse would be noise.
    let diag: Vec<f64> = (0..n).map(|i| l[(i, i)]).collect();
    let (lo, hi) = diag.iter().fold((f64::INFINITY, 0.0_f64), |(a, b), &x| {
        (a.min(x.abs()), b.max(x.abs()))
    });
    if lo <= 1e-150 || lo < 1e-8 * hi {
        return Err(QpError::NotConvex);
    }
    // J = L^-T, column-major: column j of J is row j of L^-1. Column c of L^-1 solves
    // L x = e_c by forward substitution (x_i = 0 for i < c), column by column of L (which
    // is stored by columns); x_i goes to J[c, i].
    let mut j = vec![0.0; n * n];
    let mut x_col = vec![0.0; n];
    let l_cols = l.as_slice();
    for c in 0..n {
        x_col[c..].iter_mut().for_each(|x| *x = 0.0);
        x_col[c] = 1.0;
        for k in c..n {
            x_col[k] /= diag[k];
            let xk = x_col[k];
            let below = &l_cols[k * n + k + 1..(k + 1) * n];
            for (x, l) in x_col[k + 1..].iter_mut().zip(below) {
                *x -= l * xk;
            }
        }
        for i in c..n {
            j[i * n + c] = x_col[i];
        }
    }
    let rows = scaled_rows(qp, n);
    let total = rows.count();
    // A row without a normal is 0 = b or 0 >= b: met or not whatever x.
    for (k, row) in qp.eq.iter().chain(qp.ineq).enumerate() {
        let unmet = if k < rows.n_eq { row.b.abs() } else { row.b };
        if rows.norm[k] == 0.0 && unmet > FEASIBLE {
            return Err(QpError::Infeasible(rows.constraint(k)));
        }
    }
    let mut f = Factors {
        n,
        j,
        r: vec![0.0; n * n],
        q: 0,
    };
    // The unconstrained minimum x = -J J' c.
    let mut x = vec![0.0; n];
    {
        let jc: Vec<f64> =
            f.j.chunks_exact(n)
                .map(|col| col.iter().zip(qp.linear).map(|(a, b)| a * b).sum())
                .collect();
        for (col, w) in f.j.chunks_exact(n).zip(&jc) {
            for (x, jv) in x.iter_mut().zip(col) {
                *x -= w * jv;
            }
        }
    }
    let mut active: Vec<usize> = Vec::with_capacity(n);
    let mut u: Vec<f64> = Vec::with_capacity(n);
    let mut is_active = vec![false; total];
    let (mut d, mut z, mut r) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut iterations = 0;

    // The equalities, each added by a full step (its multiplier may take either sign).
    for (k, active_k) in is_active.iter_mut().enumerate().take(rows.n_eq) {
        if !rows.present(k) {
            continue;
        }
        rows.times_j(k, &f.j, &mut d);
        f.directions(&d, &mut z, &mut r);
        let s = rows.slack(k, &x);
        let zn = rows.dot(k, &z);
        let dn = d.iter().map(|d| d * d).sum::<f64>();
        if zn <= DEPENDENT * DEPENDENT * dn {
            // In the span of the equalities already added: redundant if met, else
            // inconsistent with them.
            if s.abs() <= 1e3 * rows.tolerance(k) {
                continue;
            }
            return Err(QpError::Infeasible(Constraint::Eq(k)));
        }
        let t = -s / zn;
        for (x, z) in x.iter_mut().zip(&z) {
            *x += t * z;
        }
        for (u, r) in u.iter_mut().zip(&r) {
            *u -= t * r;
        }
        if !f.add(&mut d) {
            return Err(QpError::Infeasible(Constraint::Eq(k)));
        }
        active.push(k);
        u.push(t);
        *active_k = true;
        iterations += 1;
    }
    let n_eq_active = active.len();

    let mut preferred = vec![false; total];
    for c in warm {
        if let Some(k) = rows.id(*c) {
            preferred[k] = true;
        }
    }
    let limit = 10 * (total + n) + 100;
    loop {
        // The most violated inequality, among the warm start's first.
        let mut best: Option<(usize, f64)> = None;
        let mut best_warm: Option<(usize, f64)> = None;
        for k in rows.n_eq..total {
            if is_active[k] || !rows.present(k) {
                continue;
            }
            let s = rows.slack(k, &x);
            if s >= -rows.tolerance(k) {
                continue;
            }
            let slot = if preferred[k] {
                &mut best_warm
            } else {
                &mut best
            };
            if slot.is_none_or(|(_, worst)| s < worst) {
                *slot = Some((k, s));
            }
        }
        let Some((p, mut s_p)) = best_warm.or(best) else {
            break;
        };
        preferred[p] = false;
        let mut u_plus = 0.0;
        // Add p: full steps, or partial ones that drop a blocking constraint first.
        loop {
            iterations += 1;
            if iterations > limit {
                return Err(QpError::IterationLimit(iterations - 1));
            }
            rows.times_j(p, &f.j, &mut d);
            f.directions(&d, &mut z, &mut r);
            // The dual step: the first active inequality whose multiplier reaches zero.
            let mut t1 = f64::INFINITY;
            let mut drop_at = None;
            for i in n_eq_active..f.q {
                if r[i] > 0.0 {
                    let t = u[i] / r[i];
                    if t < t1 {
                        t1 = t;
                        drop_at = Some(i);
                    }
                }
            }
            // The primal step to meet p.
            let zn = rows.dot(p, &z);
            let dn = d.iter().map(|d| d * d).sum::<f64>();
            let t2 = if zn > DEPENDENT * DEPENDENT * dn {
                -s_p / zn
            } else {
                f64::INFINITY
            };
            let t = t1.min(t2);
            if t == f64::INFINITY {
                return Err(QpError::Infeasible(rows.constraint(p)));
            }
            for (u, r) in u.iter_mut().zip(&r).take(f.q) {
                *u -= t * r;
            }
            u_plus += t;
            if t2 < f64::INFINITY {
                for (x, z) in x.iter_mut().zip(&z) {
                    *x += t * z;
                }
            }
            if t2 <= t1 {
                // Full step: p is met and joins the active set.
                if !f.add(&mut d) {
                    return Err(QpError::Infeasible(rows.constraint(p)));
                }
                active.push(p);
                u.push(u_plus);
                is_active[p] = true;
                break;
            }
            // Partial step: the blocking constraint leaves; p is still violated.
            let i = drop_at.expect("t1 finite");
            is_active[active[i]] = false;
            active.remove(i);
            u.remove(i);
            f.drop(i);
            s_p = rows.slack(p, &x);
            if s_p >= -rows.tolerance(p) {
                // Met by the partial step alone (rounding): p stays out.
                break;
            }
        }
    }

    // Multipliers in the caller's scale: a unit-normal row's multiplier times 1/norm.
    let mut sol = Solution {
        objective: 0.0,
        eq: vec![0.0; rows.n_eq],
        ineq: vec![0.0; rows.n_ineq],
        lower: vec![0.0; n],
        upper: vec![0.0; n],
        active: active.iter().map(|&k| rows.constraint(k)).collect(),
        iterations,
        x,
    };
    for (&k, &m) in active.iter().zip(&u) {
        match rows.constraint(k) {
            Constraint::Eq(i) => sol.eq[i] = m / rows.norm[k],
            Constraint::Ineq(i) => sol.ineq[i] = m / rows.norm[k],
            Constraint::Lower(i) => sol.lower[i] = m,
            Constraint::Upper(i) => sol.upper[i] = m,
        }
    }
    let hx = qp.hessian * nalgebra::DVector::from_column_slice(&sol.x);
    sol.objective = sol
        .x
        .iter()
        .zip(hx.iter().zip(qp.linear))
        .map(|(x, (h, c))| x * (0.5 * h + c))
        .sum();
    Ok(sol)
}

fn scaled_rows(qp: &Qp, n: usize) -> Rows {
    let general = qp.eq.len() + qp.ineq.len();
    let mut a = Vec::with_capacity(general * n);
    let mut b = Vec::with_capacity(general);
    let mut norm = Vec::with_capacity(general);
    for row in qp.eq.iter().chain(qp.ineq) {
        let s = row.a.iter().map(|a| a * a).sum::<f64>().sqrt();
        let inv = if s > 0.0 { 1.0 / s } else { 0.0 };
        a.extend(row.a.iter().map(|a| a * inv));
        b.push(row.b * inv);
        norm.push(s);
    }
    Rows {
        n,
        n_eq: qp.eq.len(),
        n_ineq: qp.ineq.len(),
        a,
        b,
        norm,
        lower: qp.lower.to_vec(),
        upper: qp.upper.to_vec(),
    }
}

/// The largest violation of the constraints at x, in each row's own units.
pub fn violation(qp: &Qp, x: &[f64]) -> f64 {
    let dot = |a: &[f64]| a.iter().zip(x).map(|(a, x)| a * x).sum::<f64>();
    let eq = qp.eq.iter().map(|r| (dot(r.a) - r.b).abs());
    let ineq = qp.ineq.iter().map(|r| (r.b - dot(r.a)).max(0.0));
    let bounds = x
        .iter()
        .zip(qp.lower.iter().zip(qp.upper))
        .map(|(x, (lo, hi))| (lo - x).max(x - hi).max(0.0));
    eq.chain(ineq).chain(bounds).fold(0.0, f64::max)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::Rng;

    /// An owned problem, for the tests.
    struct Owned {
        h: DMatrix<f64>,
        c: Vec<f64>,
        eq: Vec<(Vec<f64>, f64)>,
        ineq: Vec<(Vec<f64>, f64)>,
        lower: Vec<f64>,
        upper: Vec<f64>,
    }

    impl Owned {
        fn solve(&self, warm: &[Constraint]) -> Result<Solution, QpError> {
            let eq: Vec<Row> = self.eq.iter().map(|(a, b)| Row { a, b: *b }).collect();
            let ineq: Vec<Row> = self.ineq.iter().map(|(a, b)| Row { a, b: *b }).collect();
            solve(
                &Qp {
                    hessian: &self.h,
                    linear: &self.c,
                    eq: &eq,
                    ineq: &ineq,
                    lower: &self.lower,
                    upper: &self.upper,
                },
                warm,
            )
        }

        fn n(&self) -> usize {
            self.c.len()
        }

        /// Every inequality, bounds as rows: (a, b) with a'x >= b.
        fn inequality_rows(&self) -> Vec<(Vec<f64>, f64)> {
            let n = self.n();
            let mut rows = self.ineq.clone();
            for i in 0..n {
                let mut e = vec![0.0; n];
                if self.lower[i] > f64::NEG_INFINITY {
                    e[i] = 1.0;
                    rows.push((e.clone(), self.lower[i]));
                }
                if self.upper[i] < f64::INFINITY {
                    e[i] = -1.0;
                    rows.push((e, -self.upper[i]));
                }
            }
            rows
        }

        fn objective(&self, x: &[f64]) -> f64 {
            let v = nalgebra::DVector::from_column_slice(x);
            0.5 * v.dot(&(&self.h * &v)) + self.c.iter().zip(x).map(|(c, x)| c * x).sum::<f64>()
        }

        fn violation(&self, x: &[f64]) -> f64 {
            let dot = |a: &[f64]| a.iter().zip(x).map(|(a, x)| a * x).sum::<f64>();
            let eq = self.eq.iter().map(|(a, b)| (dot(a) - b).abs());
            let ineq = self
                .inequality_rows()
                .into_iter()
                .map(|(a, b)| (b - dot(&a)).max(0.0));
            eq.chain(ineq).fold(0.0, f64::max)
        }
    }

    /// The reference by enumeration: for every set S of inequalities (bounds as rows) taken
    /// as active with the equalities, solve the KKT equations H x + c = A_E' v + A_S' w,
    /// A_E x = b_E, A_S x = b_S; the optimum of a strictly convex QP is the one solution that
    /// is feasible with w >= 0. Returns x and the multipliers w by row of
    /// `inequality_rows`.
    fn by_enumeration(p: &Owned) -> Option<(Vec<f64>, Vec<f64>)> {
        let n = p.n();
        let rows = p.inequality_rows();
        let m = rows.len();
        let mut found: Option<(Vec<f64>, Vec<f64>)> = None;
        for mask in 0u32..(1 << m) {
            let set: Vec<usize> = (0..m).filter(|k| mask & (1 << k) != 0).collect();
            let k = p.eq.len() + set.len();
            if k > n {
                continue;
            }
            let normals: Vec<(&Vec<f64>, f64)> =
                p.eq.iter()
                    .map(|(a, b)| (a, *b))
                    .chain(set.iter().map(|&s| (&rows[s].0, rows[s].1)))
                    .collect();
            let size = n + k;
            let mut kkt = DMatrix::<f64>::zeros(size, size);
            let mut rhs = nalgebra::DVector::<f64>::zeros(size);
            for i in 0..n {
                for j in 0..n {
                    kkt[(i, j)] = p.h[(i, j)];
                }
                rhs[i] = -p.c[i];
            }
            for (r, (a, b)) in normals.iter().enumerate() {
                for i in 0..n {
                    kkt[(i, n + r)] = -a[i];
                    kkt[(n + r, i)] = a[i];
                }
                rhs[n + r] = *b;
            }
            let Some(sol) = kkt.lu().solve(&rhs) else {
                continue;
            };
            let x: Vec<f64> = sol.iter().take(n).copied().collect();
            let w: Vec<f64> = sol.iter().skip(n + p.eq.len()).copied().collect();
            if p.violation(&x) > 1e-9 || w.iter().any(|w| *w < -1e-9) {
                continue;
            }
            let mut all = vec![0.0; m];
            for (s, w) in set.iter().zip(&w) {
                all[*s] = *w;
            }
            if let Some((x0, _)) = &found {
                let gap = x0
                    .iter()
                    .zip(&x)
                    .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(gap < 1e-8, "two KKT points {gap}: not strictly convex?");
            } else {
                found = Some((x, all));
            }
        }
        found
    }

    fn random_spd(rng: &mut Rng, n: usize, shift: f64) -> DMatrix<f64> {
        let m = DMatrix::from_fn(n, n, |_, _| rng.uniform(-1.0, 1.0));
        &m * m.transpose() + DMatrix::identity(n, n) * shift
    }

    /// A random problem whose constraints are met at a random x0 (some of them exactly, so
    /// that they are likely active), with `eq` equalities, `ineq` inequalities and finite
    /// bounds on every other variable.
    fn random_problem(rng: &mut Rng, n: usize, eq: usize, ineq: usize) -> Owned {
        let x0: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let row = |rng: &mut Rng| -> Vec<f64> { (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect() };
        let dot = |a: &[f64]| a.iter().zip(&x0).map(|(a, x)| a * x).sum::<f64>();
        let eq: Vec<(Vec<f64>, f64)> = (0..eq)
            .map(|_| {
                let a = row(rng);
                let b = dot(&a);
                (a, b)
            })
            .collect();
        let ineq: Vec<(Vec<f64>, f64)> = (0..ineq)
            .map(|_| {
                let a = row(rng);
                let slack = if rng.unit() < 0.3 {
                    0.0
                } else {
                    rng.uniform(0.0, 1.0)
                };
                let b = dot(&a) - slack;
                (a, b)
            })
            .collect();
        let lower = (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    x0[i] - rng.uniform(0.0, 0.5)
                } else {
                    f64::NEG_INFINITY
                }
            })
            .collect();
        let upper = (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    x0[i] + rng.uniform(0.0, 0.5)
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        Owned {
            h: random_spd(rng, n, 0.1),
            // A pull far outside: many constraints end up active.
            c: (0..n).map(|_| rng.uniform(-10.0, 10.0)).collect(),
            eq,
            ineq,
            lower,
            upper,
        }
    }

    #[test]
    fn small_problems_agree_with_kkt_enumeration() {
        let mut rng = Rng::new(11);
        let (mut active_seen, mut unique) = (0, 0);
        for case in 0..300 {
            let n = 2 + case % 3;
            let eq = case % 2;
            let ineq = 2 + case % 4;
            let p = random_problem(&mut rng, n, eq, ineq);
            let reference = by_enumeration(&p).expect("feasible by construction");
            let sol = p.solve(&[]).unwrap();
            for (a, b) in sol.x.iter().zip(&reference.0) {
                assert!(
                    (a - b).abs() < 1e-9,
                    "case {case}: {:?} vs {:?}",
                    sol.x,
                    reference.0
                );
            }
            assert!((sol.objective - p.objective(&reference.0)).abs() < 1e-9);
            // The multipliers, in the order of inequality_rows: ineq, then each bound.
            let mut ours = sol.ineq.clone();
            for i in 0..n {
                if p.lower[i] > f64::NEG_INFINITY {
                    ours.push(sol.lower[i]);
                }
                if p.upper[i] < f64::INFINITY {
                    ours.push(sol.upper[i]);
                }
            }
            // Unique where no more constraints pass through the optimum than it has
            // degrees of freedom (else any balance of theirs is a valid set).
            let rows = p.inequality_rows();
            let dot = |a: &[f64]| a.iter().zip(&reference.0).map(|(a, x)| a * x).sum::<f64>();
            let through = rows
                .iter()
                .filter(|(a, b)| (dot(a) - b).abs() < 1e-9)
                .count();
            if through + eq <= n {
                for (a, b) in ours.iter().zip(&reference.1) {
                    assert!(
                        (a - b).abs() < 1e-8,
                        "case {case}: {ours:?} vs {:?}",
                        reference.1
                    );
                }
                unique += 1;
            }
            active_seen += sol.active.len();
        }
        assert!(
            active_seen > 300,
            "the cases exercise active constraints: {active_seen}"
        );
        assert!(unique > 200, "multipliers compared in {unique} cases");
    }

    /// The same problem in clarabel (an interior-point method): its x.
    fn by_clarabel(p: &Owned) -> Vec<f64> {
        use clarabel::algebra::CscMatrix;
        use clarabel::solver::{
            DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus,
            SupportedConeT, ZeroConeT,
        };
        let n = p.n();
        let csc = |rows: &[Vec<f64>], cols: usize| {
            let mut colptr = vec![0];
            let (mut rowval, mut nzval) = (vec![], vec![]);
            for j in 0..cols {
                for (i, row) in rows.iter().enumerate() {
                    if row[j] != 0.0 {
                        rowval.push(i);
                        nzval.push(row[j]);
                    }
                }
                colptr.push(rowval.len());
            }
            CscMatrix::new(rows.len(), cols, colptr, rowval, nzval)
        };
        // A x + s = b: s = 0 for equalities, s >= 0 for a'x >= b as -a'x + s = -b.
        let mut rows: Vec<Vec<f64>> = p.eq.iter().map(|(a, _)| a.clone()).collect();
        let mut rhs: Vec<f64> = p.eq.iter().map(|(_, b)| *b).collect();
        for (a, b) in p.inequality_rows() {
            rows.push(a.iter().map(|x| -x).collect());
            rhs.push(-b);
        }
        let upper: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| if j >= i { p.h[(i, j)] } else { 0.0 })
                    .collect()
            })
            .collect();
        let mut cones: Vec<SupportedConeT<f64>> = vec![];
        if !p.eq.is_empty() {
            cones.push(ZeroConeT(p.eq.len()));
        }
        cones.push(NonnegativeConeT(rows.len() - p.eq.len()));
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .tol_gap_abs(1e-12)
            .tol_gap_rel(1e-12)
            .tol_feas(1e-12)
            .max_iter(500)
            .build()
            .unwrap();
        let mut s = DefaultSolver::new(
            &csc(&upper, n),
            &p.c,
            &csc(&rows, n),
            &rhs,
            &cones,
            settings,
        )
        .unwrap();
        s.solve();
        assert!(
            matches!(
                s.solution.status,
                SolverStatus::Solved | SolverStatus::AlmostSolved
            ),
            "{:?}",
            s.solution.status
        );
        s.solution.x.clone()
    }

    #[test]
    fn random_strictly_convex_problems_agree_with_clarabel() {
        let mut rng = Rng::new(5);
        for case in 0..60 {
            let n = 10 + case % 21;
            let p = random_problem(&mut rng, n, case % 3, 3 * n);
            let ours = p.solve(&[]).unwrap();
            let theirs = by_clarabel(&p);
            let gap = ours
                .x
                .iter()
                .zip(&theirs)
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(
                gap < 1e-8,
                "case {case} (n = {n}): |x - x_clarabel| = {gap:e}"
            );
            assert!(p.violation(&ours.x) < 1e-10, "case {case}");
            // Its multipliers satisfy stationarity: H x + c = A_E'v + sum w a.
            let mut residual: Vec<f64> = (&p.h * nalgebra::DVector::from_column_slice(&ours.x))
                .iter()
                .zip(&p.c)
                .map(|(h, c)| h + c)
                .collect();
            for ((a, _), v) in
                p.eq.iter()
                    .zip(&ours.eq)
                    .chain(p.ineq.iter().zip(&ours.ineq))
            {
                for (r, a) in residual.iter_mut().zip(a) {
                    *r -= v * a;
                }
            }
            for (r, (lo, hi)) in residual.iter_mut().zip(ours.lower.iter().zip(&ours.upper)) {
                *r -= lo - hi;
            }
            let worst = residual.iter().fold(0.0_f64, |m, r| m.max(r.abs()));
            assert!(worst < 1e-8, "case {case}: stationarity residual {worst:e}");
            assert!(ours
                .ineq
                .iter()
                .chain(&ours.lower)
                .chain(&ours.upper)
                .all(|w| *w >= 0.0));
        }
    }

    /// Problems of REDUCE_FROM variables or more whose warm start fixes a quarter of them or
    /// more at bounds: solved with those variables fixed first (`solve_reduced`), they agree
    /// with clarabel whether the warm start is right (its own active set), half right (the
    /// active bounds and as many inactive ones, which must be released), or wrong (every
    /// bound on the other side: released, or the whole problem solved).
    #[test]
    fn fixing_the_warm_starts_bounds_gives_the_whole_problems_optimum() {
        let mut rng = Rng::new(17);
        let (mut reduced_cheaper, mut cases) = (0, 0);
        for case in 0..24 {
            let n = REDUCE_FROM + 3 * case % 30;
            let mut p = random_problem(&mut rng, n, 1 + case % 2, 4);
            // Bounds on every variable, so that about half end up active.
            for i in 0..n {
                if p.lower[i] == f64::NEG_INFINITY {
                    p.lower[i] = -1.0 - rng.uniform(0.0, 0.5);
                    p.upper[i] = 1.0 + rng.uniform(0.0, 0.5);
                }
            }
            let theirs = by_clarabel(&p);
            let cold = p.solve(&[]).unwrap();
            let bounds: Vec<Constraint> = cold
                .active
                .iter()
                .copied()
                .filter(|c| matches!(c, Constraint::Lower(_) | Constraint::Upper(_)))
                .collect();
            assert!(
                bounds.len() >= n / 4,
                "case {case}: {} of {n} bounds active",
                bounds.len()
            );
            let inactive = (0..n).filter(|&i| {
                !bounds.contains(&Constraint::Lower(i)) && !bounds.contains(&Constraint::Upper(i))
            });
            let half: Vec<Constraint> = bounds
                .iter()
                .copied()
                .chain(inactive.take(bounds.len()).map(Constraint::Lower))
                .collect();
            let wrong: Vec<Constraint> = bounds
                .iter()
                .map(|c| match *c {
                    Constraint::Lower(i) => Constraint::Upper(i),
                    Constraint::Upper(i) => Constraint::Lower(i),
                    other => other,
                })
                .collect();
            for (what, warm) in [("own", &cold.active), ("half", &half), ("wrong", &wrong)] {
                let sol = p.solve(warm).unwrap();
                let gap = sol
                    .x
                    .iter()
                    .zip(&theirs)
                    .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
                assert!(
                    gap < 1e-8,
                    "case {case} ({what}, n = {n}): |x - x_clarabel| = {gap:e}"
                );
                assert!(p.violation(&sol.x) < 1e-10, "case {case} ({what})");
                // The bounds' multipliers are those of the whole problem's: >= 0, and the
                // same as the cold solve's.
                for (a, b) in sol
                    .lower
                    .iter()
                    .chain(&sol.upper)
                    .zip(cold.lower.iter().chain(&cold.upper))
                {
                    assert!(
                        *a >= 0.0 && (a - b).abs() < 1e-7 * (1.0 + b.abs()),
                        "case {case} ({what}): multiplier {a}, cold {b}"
                    );
                }
                assert!(
                    (sol.objective - cold.objective).abs() < 1e-9 * (1.0 + cold.objective.abs())
                );
                if what == "own" {
                    cases += 1;
                    reduced_cheaper += usize::from(sol.iterations < cold.iterations / 2);
                }
            }
        }
        // From its own active set the smaller QP has only its free variables' constraints to
        // add: far fewer steps than the cold solve.
        assert_eq!(reduced_cheaper, cases);
    }

    /// Warm-started from its own active set, a problem takes no more steps and gives the same
    /// x; so does a perturbed problem (the SQP's next iteration) from the first one's.
    #[test]
    fn a_warm_start_gives_the_same_optimum_in_fewer_steps() {
        let mut rng = Rng::new(3);
        let (mut cold_steps, mut warm_steps) = (0, 0);
        for _ in 0..20 {
            let p = random_problem(&mut rng, 20, 1, 60);
            let first = p.solve(&[]).unwrap();
            let mut q = Owned {
                h: &p.h + random_spd(&mut rng, 20, 0.0) * 0.01,
                c: p.c.iter().map(|c| c + rng.uniform(-0.05, 0.05)).collect(),
                ..p
            };
            q.ineq
                .iter_mut()
                .for_each(|(_, b)| *b += rng.uniform(-1e-3, 1e-3));
            let cold = q.solve(&[]).unwrap();
            let warm = q.solve(&first.active).unwrap();
            let gap = cold
                .x
                .iter()
                .zip(&warm.x)
                .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(gap < 1e-10, "{gap:e}");
            cold_steps += cold.iterations;
            warm_steps += warm.iterations;
        }
        assert!(
            warm_steps < cold_steps,
            "warm {warm_steps}, cold {cold_steps}"
        );
    }

    fn one_d(lower: f64, upper: f64, ineq: Vec<(Vec<f64>, f64)>) -> Owned {
        Owned {
            h: DMatrix::identity(1, 1),
            c: vec![-1.0],
            eq: vec![],
            ineq,
            lower: vec![lower],
            upper: vec![upper],
        }
    }

    #[test]
    fn infeasible_problems_say_which_constraint_fails() {
        // x >= 1 (a row) and x <= 0 (a bound).
        let e = one_d(f64::NEG_INFINITY, 0.0, vec![(vec![1.0], 1.0)])
            .solve(&[])
            .unwrap_err();
        assert!(matches!(e, QpError::Infeasible(_)), "{e:?}");
        assert!(e.to_string().starts_with("QP infeasible: the "), "{e}");
        // Two inconsistent equalities: x + y = 1 and 2x + 2y = 3.
        let p = Owned {
            h: DMatrix::identity(2, 2),
            c: vec![0.0; 2],
            eq: vec![(vec![1.0, 1.0], 1.0), (vec![2.0, 2.0], 3.0)],
            ineq: vec![],
            lower: vec![f64::NEG_INFINITY; 2],
            upper: vec![f64::INFINITY; 2],
        };
        assert_eq!(
            p.solve(&[]).unwrap_err(),
            QpError::Infeasible(Constraint::Eq(1))
        );
        // The same, consistent: the second is redundant.
        let p = Owned {
            eq: vec![(vec![1.0, 1.0], 1.0), (vec![2.0, 2.0], 2.0)],
            ..p
        };
        let x = p.solve(&[]).unwrap().x;
        assert!(
            (x[0] - 0.5).abs() < 1e-12 && (x[1] - 0.5).abs() < 1e-12,
            "{x:?}"
        );
        // An empty row: 0 >= 1.
        let e = one_d(-1.0, 1.0, vec![(vec![0.0], 1.0)])
            .solve(&[])
            .unwrap_err();
        assert_eq!(e, QpError::Infeasible(Constraint::Ineq(0)));
        // Three half-planes with no common point: x >= 1, y >= 1, x + y <= 1.
        let p = Owned {
            h: DMatrix::identity(2, 2),
            c: vec![0.0; 2],
            eq: vec![],
            ineq: vec![
                (vec![1.0, 0.0], 1.0),
                (vec![0.0, 1.0], 1.0),
                (vec![-1.0, -1.0], -1.0),
            ],
            lower: vec![f64::NEG_INFINITY; 2],
            upper: vec![f64::INFINITY; 2],
        };
        assert!(matches!(p.solve(&[]).unwrap_err(), QpError::Infeasible(_)));
    }

    #[test]
    fn bad_input_is_an_error_naming_it() {
        let e = |p: Owned| p.solve(&[]).unwrap_err().to_string();
        let mut p = one_d(-1.0, 1.0, vec![]);
        p.c[0] = f64::NAN;
        assert!(e(p).contains("linear[0] is NaN"));
        let p = one_d(2.0, 1.0, vec![]);
        assert!(e(p).contains("lower must not exceed upper"));
        let p = one_d(-1.0, 1.0, vec![(vec![1.0, 2.0], 0.0)]);
        assert!(e(p).contains("ineq[0] has 2 entries, not 1"));
        let p = one_d(-1.0, 1.0, vec![(vec![f64::INFINITY], 0.0)]);
        assert!(e(p).contains("ineq[0].a[0] is inf"));
        let mut p = one_d(-1.0, 1.0, vec![]);
        p.h[(0, 0)] = -1.0;
        assert_eq!(p.solve(&[]).unwrap_err(), QpError::NotConvex);
        let mut p = one_d(-1.0, 1.0, vec![]);
        p.h = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
        assert!(e(p).contains("the Hessian is 2 x 2, the linear term has 1 entries"));
        let p = Owned {
            h: DMatrix::identity(0, 0),
            c: vec![],
            eq: vec![],
            ineq: vec![],
            lower: vec![],
            upper: vec![],
        };
        assert!(e(p).contains("no variables"));
        // A singular Hessian is not strictly convex.
        let p = Owned {
            h: DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]),
            c: vec![0.0; 2],
            eq: vec![],
            ineq: vec![],
            lower: vec![-1.0; 2],
            upper: vec![1.0; 2],
        };
        assert_eq!(p.solve(&[]).unwrap_err(), QpError::NotConvex);
    }

    /// Degenerate vertices: the same row many times, and more constraints through the
    /// optimum than variables. min (x-2)^2 + (y-2)^2 with x <= 1, y <= 1, x + y <= 2 (each
    /// three times over): the optimum (1, 1), where all of them are active.
    #[test]
    fn degenerate_constraints_are_solved() {
        let rows = [
            (vec![-1.0, 0.0], -1.0),
            (vec![0.0, -1.0], -1.0),
            (vec![-1.0, -1.0], -2.0),
        ];
        let ineq: Vec<(Vec<f64>, f64)> = rows.iter().cycle().take(9).cloned().collect();
        let p = Owned {
            h: DMatrix::identity(2, 2) * 2.0,
            c: vec![-4.0, -4.0],
            eq: vec![],
            ineq,
            lower: vec![-10.0, -10.0],
            upper: vec![1.0, 1.0],
        };
        let s = p.solve(&[]).unwrap();
        assert!(
            (s.x[0] - 1.0).abs() < 1e-12 && (s.x[1] - 1.0).abs() < 1e-12,
            "{s:?}"
        );
        // The multipliers balance the pull (2, 2) whichever constraints hold it.
        let pull_x: f64 = s.upper[0]
            + s.ineq.iter().step_by(3).sum::<f64>()
            + s.ineq.iter().skip(2).step_by(3).sum::<f64>();
        assert!((pull_x - 2.0).abs() < 1e-10, "{s:?}");
        // Warm-started from every constraint at once.
        let all: Vec<Constraint> = (0..9).map(Constraint::Ineq).collect();
        let w = p.solve(&all).unwrap();
        assert!(
            (w.x[0] - 1.0).abs() < 1e-12 && (w.x[1] - 1.0).abs() < 1e-12,
            "{w:?}"
        );
    }
}
