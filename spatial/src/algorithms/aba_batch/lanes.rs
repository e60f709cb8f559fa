//! Numbers of four states at once: [`L`], one `f64` per lane, and the few 3- and 6-vector and
//! matrix operations the batch ABA needs, each lane done as the scalar algebra does it. Written
//! as plain loops over the lanes, which the compiler turns into vector instructions.

// Matrices and vectors by index, as the book writes them.
#![allow(clippy::needless_range_loop)]

use std::ops::{Add, AddAssign, Mul, Sub, SubAssign};

use crate::algebra::{Matrix3, Vector3};

/// Lanes: states computed together.
pub const LANES: usize = 4;

/// One number for each of [`LANES`] states.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(32))]
pub struct L(pub [f64; LANES]);

impl L {
    /// Zero in every lane.
    pub const ZERO: L = L([0.0; LANES]);

    /// `x` in every lane.
    #[inline(always)]
    pub fn splat(x: f64) -> L {
        L([x; LANES])
    }

    /// `f` of each lane.
    #[inline(always)]
    pub fn map(self, f: impl Fn(f64) -> f64) -> L {
        let mut out = self.0;
        for x in &mut out {
            *x = f(*x);
        }
        L(out)
    }

    /// The first lane that is not more than 0 (or is NaN), if any.
    #[inline(always)]
    pub fn any_not_positive(self) -> Option<usize> {
        self.0.iter().position(|&x| x <= 0.0 || x.is_nan())
    }
}

macro_rules! lanewise {
    ($trait:ident, $method:ident, $op:tt) => {
        impl $trait for L {
            type Output = L;
            #[inline(always)]
            fn $method(self, o: L) -> L {
                let mut out = self.0;
                for k in 0..LANES {
                    out[k] $op o.0[k];
                }
                L(out)
            }
        }
    };
}
lanewise!(Add, add, +=);
lanewise!(Sub, sub, -=);
lanewise!(Mul, mul, *=);

impl Mul<f64> for L {
    type Output = L;
    #[inline(always)]
    fn mul(self, k: f64) -> L {
        self.map(|x| x * k)
    }
}

impl AddAssign for L {
    #[inline(always)]
    fn add_assign(&mut self, o: L) {
        *self = *self + o;
    }
}

impl SubAssign for L {
    #[inline(always)]
    fn sub_assign(&mut self, o: L) {
        *self = *self - o;
    }
}

/// A 3-vector of lanes.
type V3 = [L; 3];
/// A spatial vector of lanes, linear part first (Pinocchio's order).
pub type V6 = [L; 6];
/// A 3 x 3 matrix of lanes, row-major.
type M3 = [[L; 3]; 3];
/// A 6 x 6 matrix of lanes, row-major.
pub type M6 = [[L; 6]; 6];

#[inline(always)]
fn cross(a: &V3, b: &V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[inline(always)]
fn add3(a: &V3, b: &V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[inline(always)]
fn sub3(a: &V3, b: &V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The linear and angular halves of a spatial vector.
#[inline(always)]
pub fn halves(x: &V6) -> (V3, V3) {
    ([x[0], x[1], x[2]], [x[3], x[4], x[5]])
}

#[inline(always)]
pub fn join(linear: V3, angular: V3) -> V6 {
    [linear[0], linear[1], linear[2], angular[0], angular[1], angular[2]]
}

/// `r v`.
#[inline(always)]
fn mul3(r: &M3, v: &V3) -> V3 {
    let mut out = [L::ZERO; 3];
    for i in 0..3 {
        out[i] = r[i][0] * v[0] + r[i][1] * v[1] + r[i][2] * v[2];
    }
    out
}

/// `r^T v`.
#[inline(always)]
fn tr_mul3(r: &M3, v: &V3) -> V3 {
    let mut out = [L::ZERO; 3];
    for i in 0..3 {
        out[i] = r[0][i] * v[0] + r[1][i] * v[1] + r[2][i] * v[2];
    }
    out
}

/// `a b`.
#[inline(always)]
fn mat3(a: &M3, b: &M3) -> M3 {
    let mut out = [[L::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

/// `a b` with `a` the same in every lane.
#[inline(always)]
pub fn const_mat3(a: &Matrix3, b: &M3) -> M3 {
    let mut out = [[L::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = b[0][j] * a[(i, 0)] + b[1][j] * a[(i, 1)] + b[2][j] * a[(i, 2)];
        }
    }
    out
}

/// `a v` with `a` the same in every lane.
#[inline(always)]
pub fn const_mul3(a: &Matrix3, v: &V3) -> V3 {
    let mut out = [L::ZERO; 3];
    for i in 0..3 {
        out[i] = v[0] * a[(i, 0)] + v[1] * a[(i, 1)] + v[2] * a[(i, 2)];
    }
    out
}

/// `v` in every lane.
#[inline(always)]
pub fn splat3(v: &Vector3) -> V3 {
    [L::splat(v.x), L::splat(v.y), L::splat(v.z)]
}

/// `[p]x m`: each column of `m` crossed by `p`.
#[inline(always)]
fn skew_mul(p: &V3, m: &M3) -> M3 {
    let mut out = [[L::ZERO; 3]; 3];
    for j in 0..3 {
        let column = cross(p, &[m[0][j], m[1][j], m[2][j]]);
        for i in 0..3 {
            out[i][j] = column[i];
        }
    }
    out
}

/// `m [p]x`: row i is `m`'s row i crossed by `p`.
#[inline(always)]
fn mul_skew(m: &M3, p: &V3) -> M3 {
    [cross(&m[0], p), cross(&m[1], p), cross(&m[2], p)]
}

#[inline(always)]
fn transpose3(m: &M3) -> M3 {
    let mut out = [[L::ZERO; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = m[j][i];
        }
    }
    out
}

/// A rigid transform of lanes `aMb`: rotation (row-major) and translation.
#[derive(Clone, Copy, Debug, Default)]
pub struct Se3 {
    pub rotation: M3,
    pub translation: V3,
}

impl Se3 {
    /// Expresses in `b` a motion given in `a`.
    #[inline(always)]
    pub fn act_inv_motion(&self, m: &V6) -> V6 {
        let (linear, angular) = halves(m);
        let shifted = sub3(&linear, &cross(&self.translation, &angular));
        join(tr_mul3(&self.rotation, &shifted), tr_mul3(&self.rotation, &angular))
    }

    /// Expresses in `a` a force given in `b`.
    #[inline(always)]
    pub fn act_force(&self, f: &V6) -> V6 {
        let (linear, angular) = halves(f);
        let linear = mul3(&self.rotation, &linear);
        let angular = add3(&mul3(&self.rotation, &angular), &cross(&self.translation, &linear));
        join(linear, angular)
    }

    /// Adds to `target` (in `a`) the symmetric 6 x 6 inertia operator `m` given in `b`,
    /// blockwise as [`SE3::act_inertia_matrix`](crate::SE3::act_inertia_matrix) does.
    #[inline(always)]
    pub fn add_act_inertia_matrix(&self, m: &M6, target: &mut M6) {
        let mut blocks = [[[L::ZERO; 3]; 3]; 3];
        for (b, (r0, c0)) in blocks.iter_mut().zip([(0, 0), (0, 3), (3, 3)]) {
            for i in 0..3 {
                for j in 0..3 {
                    b[i][j] = m[r0 + i][c0 + j];
                }
            }
        }
        let r = &self.rotation;
        let rt = transpose3(r);
        let rotate = |b: &M3| mat3(&mat3(r, b), &rt);
        let (a, b, c) = (rotate(&blocks[0]), rotate(&blocks[1]), rotate(&blocks[2]));
        let p = &self.translation;
        let a_p = mul_skew(&a, p);
        let pb = skew_mul(p, &b);
        let pa_p = skew_mul(p, &a_p);
        for i in 0..3 {
            for j in 0..3 {
                let b_out = b[i][j] - a_p[i][j];
                target[i][j] += a[i][j];
                target[i][3 + j] += b_out;
                target[3 + j][i] += b_out;
                target[3 + i][3 + j] += c[i][j] - pa_p[i][j] + pb[i][j] + pb[j][i];
            }
        }
    }
}

/// The motion cross product `v x m`.
#[inline(always)]
pub fn cross_motion(v: &V6, m: &V6) -> V6 {
    let ((vl, va), (ml, ma)) = (halves(v), halves(m));
    join(add3(&cross(&va, &ml), &cross(&vl, &ma)), cross(&va, &ma))
}

/// The force cross product `v x* f`.
#[inline(always)]
pub fn cross_force(v: &V6, f: &V6) -> V6 {
    let ((vl, va), (fl, fa)) = (halves(v), halves(f));
    join(cross(&va, &fl), add3(&cross(&va, &fa), &cross(&vl, &fl)))
}

/// `m x`.
#[inline(always)]
pub fn mul6(m: &M6, x: &V6) -> V6 {
    let mut out = [L::ZERO; 6];
    for i in 0..6 {
        out[i] = dot6(&m[i], x);
    }
    out
}

#[inline(always)]
pub fn dot6(a: &V6, b: &V6) -> L {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

/// The Cholesky factor `G` (lower, `m = G G^T`) of a symmetric 6 x 6 matrix in each lane, or the
/// first lane whose matrix is not positive definite.
#[inline(always)]
pub fn cholesky6(m: &M6) -> Result<M6, usize> {
    let mut g = [[L::ZERO; 6]; 6];
    for j in 0..6 {
        let mut d = m[j][j];
        for k in 0..j {
            d -= g[j][k] * g[j][k];
        }
        if let Some(lane) = d.any_not_positive() {
            return Err(lane);
        }
        let root = d.map(f64::sqrt);
        let inv = root.map(|x| 1.0 / x);
        g[j][j] = root;
        for i in j + 1..6 {
            let mut s = m[i][j];
            for k in 0..j {
                s -= g[i][k] * g[j][k];
            }
            g[i][j] = s * inv;
        }
    }
    Ok(g)
}

/// `x` with `G G^T x = b`, from [`cholesky6`]'s factor.
#[inline(always)]
pub fn cholesky6_solve(g: &M6, b: &V6) -> V6 {
    let mut y = *b;
    let mut inverse = [L::ZERO; 6];
    for i in 0..6 {
        inverse[i] = g[i][i].map(|x| 1.0 / x);
    }
    for i in 0..6 {
        for k in 0..i {
            y[i] -= g[i][k] * y[k];
        }
        y[i] = y[i] * inverse[i];
    }
    for i in (0..6).rev() {
        for k in i + 1..6 {
            y[i] -= g[k][i] * y[k];
        }
        y[i] = y[i] * inverse[i];
    }
    y
}
