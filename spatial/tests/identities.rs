//! Identities of rigid-body dynamics that hold for any model and state, checked on every
//! shipped model (the oracle URDFs but Talos, and the paper vehicle), with a fixed and with a
//! free-flyer base, at several random states.
//!
//! Tolerances come from floating point, not from what passes:
//! - `U = f64::EPSILON` (2.2e-16). An O(n)-operation recursion over a tree of depth d with
//!   nv <= 40 accumulates a relative error of a few hundred U at most, so results that two
//!   algorithms compute independently must agree to `TIGHT = 1e-12` relative to the size of
//!   the terms summed (not of the result, which may cancel).
//! - Solving with M loses cond(M): the forward error of a solve is bounded by
//!   `TIGHT * cond(M)` relative to the right-hand side's terms (for ABA inverting RNEA, `tau`
//!   and `nle` as well as `M a`), its backward error (the residual) by `TIGHT`.
//! - Central differences with step h have a truncation error h^2 |f'''| / 6 and a rounding
//!   error about U |f| / h. With h = 1e-5, states of order one (|v|, |a| <= 1, so the motion's
//!   time scale is about 1 s) and the O(1)-O(100) magnitudes of these models, both are below
//!   1e-9 relative to the scale of the terms; `FD = 1e-7` leaves two decades of margin. Each
//!   finite-difference check also computes the difference at 10 h: where that error is above
//!   rounding, it must be larger than the one at h (truncation, shrinking as h^2, is what is
//!   left), so a wrong derivative whose error happened to be small cannot pass.

mod common;

use common::{FD, H, State, TIGHT, amax, axpy, condition, dv, forward_error_scale, norm_inf, step};
use nalgebra::{DMatrix, Matrix6xX};
use rand::SeedableRng;
use rand::rngs::SmallRng;
use spatial::urdf::{self, Root};
use spatial::{Data, Force, JointKind, Model, ReferenceFrame};

const STATES: u64 = 3;

const URDFS: [&str; 10] = [
    "oracle-tests/urdf/a1.urdf",
    "oracle-tests/urdf/anymal_c.urdf",
    "oracle-tests/urdf/b1.urdf",
    "oracle-tests/urdf/go1.urdf",
    "oracle-tests/urdf/hyq.urdf",
    "oracle-tests/urdf/panda.urdf",
    "oracle-tests/urdf/solo12.urdf",
    "oracle-tests/urdf/ur5.urdf",
    "oracle-tests/urdf/zoo.urdf",
    "models/vehicle.urdf",
];

struct Case {
    name: String,
    model: Model,
    states: Vec<State>,
}

fn cases() -> Vec<Case> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = Vec::new();
    for (k, file) in URDFS.iter().enumerate() {
        for (base, label) in [(Root::Fixed, "fixed"), (Root::FreeFlyer, "free-flyer")] {
            let model =
                urdf::from_path(root.join(file), base).unwrap_or_else(|e| panic!("{file}: {e}"));
            let states = (0..STATES)
                .map(|i| State::random(&model, 1000 * k as u64 + 10 * base as u64 + i))
                .collect();
            let name = format!("{} ({label})", file.rsplit('/').next().unwrap());
            out.push(Case { name, model, states });
        }
    }
    out
}

/// Runs `body` on every state of every case, with one `Data` per case and a label
/// "file (base) #k" for the messages.
fn for_each_state(mut body: impl FnMut(&Case, &mut Data, &State, &str)) {
    for case in cases() {
        let mut data = Data::new(&case.model);
        for (k, s) in case.states.iter().enumerate() {
            body(&case, &mut data, s, &format!("{} #{k}", case.name));
        }
    }
}

/// The worst residual of one identity over all cases, and the cases over its tolerance.
struct Worst {
    identity: &'static str,
    tolerance: f64,
    worst: f64,
    at: String,
    failures: Vec<String>,
}

impl Worst {
    fn new(identity: &'static str, tolerance: f64) -> Self {
        Self { identity, tolerance, worst: 0.0, at: String::new(), failures: Vec::new() }
    }

    /// Records a relative error `error` (NaN fails).
    fn record(&mut self, at: impl Into<String>, error: f64) {
        let at = at.into();
        if error.is_nan() || error > self.tolerance {
            self.failures.push(format!("{at}: {error:.3e}"));
        }
        if self.at.is_empty() || error.is_nan() || error > self.worst {
            self.worst = error;
            self.at = at;
        }
    }

    fn finish(self) {
        println!(
            "{}: worst {:.2e} at {} (tolerance {:.0e})",
            self.identity, self.worst, self.at, self.tolerance
        );
        assert!(
            self.failures.is_empty(),
            "{} over the tolerance {:e} in {} case(s):\n{}",
            self.identity,
            self.tolerance,
            self.failures.len(),
            self.failures.join("\n")
        );
    }
}

/// Error of a central difference at step h and at 10 h: the first must be within the
/// tolerance, and not larger than the second (else the derivative is wrong, not the step).
fn central(worst: &mut Worst, at: &str, mut error_at: impl FnMut(f64) -> f64) {
    let (e, e_coarse) = (error_at(H), error_at(10.0 * H));
    worst.record(at.to_string(), e);
    if e_coarse > 1e-3 * FD {
        assert!(
            e < e_coarse,
            "{at}: {}: the error does not shrink with h ({e:.2e} at h, {e_coarse:.2e} at 10 h)",
            worst.identity
        );
    }
}

fn mass_matrix(case: &Case, data: &mut Data, q: &[f64]) -> DMatrix<f64> {
    spatial::crba(&case.model, data, q).unwrap().clone()
}

#[test]
fn aba_inverts_rnea() {
    let mut forward = Worst::new(
        "ABA(q, v, RNEA(q, v, a)) = a, |error| / (cond(M) (|a| + (|tau| + |nle|) / ||M||))",
        TIGHT,
    );
    let mut backward = Worst::new("RNEA(q, v, ABA(q, v, tau)) = tau, relative to the terms", TIGHT);
    let mut worst_cond: (f64, String) = (0.0, String::new());
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        let m = mass_matrix(case, data, &s.q);
        let cond = condition(&m);
        if cond > worst_cond.0 {
            worst_cond = (cond, at.to_string());
        }
        let nle = spatial::nonlinear_effects(model, data, &s.q, &s.v).unwrap().clone();
        let tau = spatial::rnea(model, data, &s.q, &s.v, &s.a).unwrap().clone();
        let a = spatial::aba(model, data, &s.q, &s.v, tau.as_slice()).unwrap().clone();
        let scale = forward_error_scale(&m, &s.a, tau.as_slice(), nle.as_slice());
        forward.record(at, (&a - dv(&s.a)).amax() / scale);

        let a = spatial::aba(model, data, &s.q, &s.v, &s.tau).unwrap().clone();
        let tau = spatial::rnea(model, data, &s.q, &s.v, a.as_slice()).unwrap().clone();
        let scale = norm_inf(&m) * a.amax() + nle.amax() + amax(&s.tau);
        backward.record(at, (&tau - dv(&s.tau)).amax() / scale);
    });
    println!("largest cond(M): {:.2e} at {}", worst_cond.0, worst_cond.1);
    forward.finish();
    backward.finish();
}

#[test]
fn mass_matrix_and_nonlinear_effects_make_rnea() {
    let mut worst = Worst::new("M(q) a + nle(q, v) = RNEA(q, v, a)", TIGHT);
    for_each_state(|case, data, s, at| {
        let m = mass_matrix(case, data, &s.q);
        let nle = spatial::nonlinear_effects(&case.model, data, &s.q, &s.v).unwrap().clone();
        let tau = spatial::rnea(&case.model, data, &s.q, &s.v, &s.a).unwrap().clone();
        let scale = norm_inf(&m) * amax(&s.a) + nle.amax();
        worst.record(at, (&m * dv(&s.a) + &nle - &tau).amax() / scale);
    });
    worst.finish();
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    // crba writes both triangles from the same number, so this is in fact exactly 0.
    let mut asymmetry = Worst::new("M - M^T, relative to max |M|", TIGHT);
    let mut smallest = f64::INFINITY;
    for_each_state(|case, data, s, at| {
        let m = mass_matrix(case, data, &s.q);
        asymmetry.record(at, (&m - m.transpose()).amax() / m.amax());
        let eigen = m.clone().symmetric_eigenvalues();
        assert!(eigen.min() > 0.0, "{at}: M has eigenvalue {}", eigen.min());
        // The eigenvalues are exact to about U ||M||; the smallest must clear that.
        assert!(
            eigen.min() > 1e3 * f64::EPSILON * eigen.max(),
            "{at}: M is numerically singular ({:e})",
            eigen.min()
        );
        smallest = smallest.min(eigen.min() / eigen.max());
        assert!(m.clone().cholesky().is_some(), "{at}: nalgebra's Cholesky fails");
        spatial::cholesky_decompose(&case.model, data).unwrap_or_else(|e| panic!("{at}: {e}"));
    });
    println!("smallest eigenvalue / largest: {smallest:.2e}");
    asymmetry.finish();
}

#[test]
fn cholesky_solves_and_inverts() {
    let mut residual = Worst::new("cholesky_solve(M x): |M y - M x| / (||M|| |y|)", TIGHT);
    let mut forward = Worst::new("cholesky_solve(M x) = x, |y - x| / (cond(M) |x|)", TIGHT);
    let mut inverse = Worst::new("M * mass_matrix_inverse = I, ||M X - I|| / (||M|| ||X||)", TIGHT);
    let mut symmetric =
        Worst::new("mass_matrix_inverse symmetric, relative to cond(M) max |X|", TIGHT);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        let m = mass_matrix(case, data, &s.q);
        let cond = condition(&m);
        spatial::cholesky_decompose(model, data).unwrap();
        let x = dv(&s.a);
        let b = &m * &x;
        let mut y = b.clone();
        spatial::cholesky_solve(model, data, y.as_mut_slice()).unwrap();
        residual.record(at, (&m * &y - &b).amax() / (norm_inf(&m) * y.amax()));
        forward.record(at, (&y - &x).amax() / (cond * x.amax()));

        let inv = spatial::mass_matrix_inverse(model, data).unwrap().clone();
        let identity = DMatrix::<f64>::identity(model.nv(), model.nv());
        inverse.record(at, norm_inf(&(&m * &inv - &identity)) / (norm_inf(&m) * norm_inf(&inv)));
        symmetric.record(at, (&inv - inv.transpose()).amax() / inv.amax() / cond);
    });
    residual.finish();
    forward.finish();
    inverse.finish();
    symmetric.finish();
}

#[test]
fn generalized_gravity_is_rnea_at_rest() {
    let mut worst = Worst::new("generalized_gravity(q) = RNEA(q, 0, 0)", TIGHT);
    for_each_state(|case, data, s, at| {
        let zero = vec![0.0; case.model.nv()];
        let g = spatial::generalized_gravity(&case.model, data, &s.q).unwrap().clone();
        let tau = spatial::rnea(&case.model, data, &s.q, &zero, &zero).unwrap().clone();
        // Scale: the gravity torques of the heaviest subtree, total weight times 1 m.
        let scale = g.amax().max(case.model.total_mass() * 9.81);
        worst.record(at, (&g - &tau).amax() / scale);
    });
    worst.finish();
}

#[test]
fn kinetic_energy_is_the_mass_matrix_quadratic_form() {
    let mut worst =
        Worst::new("kinetic_energy = v^T M v / 2, relative to |v|^T |M| |v| / 2", TIGHT);
    for_each_state(|case, data, s, at| {
        let m = mass_matrix(case, data, &s.q);
        let v = dv(&s.v);
        let ke = spatial::kinetic_energy(&case.model, data, &s.q, &s.v).unwrap();
        assert!(ke >= 0.0);
        let quadratic = 0.5 * v.dot(&(&m * &v));
        let vabs = v.abs();
        let scale = 0.5 * vabs.dot(&(m.abs() * &vabs));
        worst.record(at, (ke - quadratic).abs() / scale);
    });
    worst.finish();
}

/// The centroidal momentum summed body by body from forward kinematics: each body's
/// momentum `I_i v_i`, moved to the world and then to the centre of mass.
fn momentum_of_bodies(model: &Model, data: &mut Data, q: &[f64], v: &[f64]) -> (Force, f64) {
    spatial::forward_kinematics_velocity(model, data, q, v).unwrap();
    let (mut total, mut scale) = (Force::zero(), 0.0);
    for (i, joint) in model.joints().iter().enumerate() {
        let world = data.joint_placements()[i]
            .act_force(&joint.inertia.mul_motion(&data.joint_velocities()[i]));
        scale += world.linear.amax() + world.angular.amax();
        total += world;
    }
    let com = *spatial::center_of_mass(model, data, q).unwrap();
    (total.moment_about(&com), scale)
}

#[test]
fn centroidal_map_gives_the_momentum() {
    let mut hg = Worst::new("Ag v = hg = sum of body momenta about the CoM", TIGHT);
    let mut jcom = Worst::new("Jcom v = vcom", TIGHT);
    let mut rows = Worst::new("Ag[0..3] = total mass * Jcom", TIGHT);
    let mut inertia = Worst::new("linear part of hg = total mass * vcom", TIGHT);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        if model.total_mass() == 0.0 {
            return;
        }
        let ag = spatial::ccrba(model, data, &s.q, &s.v).unwrap().clone();
        let h = *data.centroidal_momentum();
        let ag_v = &ag * dv(&s.v);
        let scale_ag = ag.abs().column_sum().amax() * amax(&s.v);
        hg.record(format!("{at} Ag v"), (ag_v - h.to_vector()).amax() / scale_ag);
        let (bodies, scale) = momentum_of_bodies(model, data, &s.q, &s.v);
        hg.record(format!("{at} bodies"), (bodies.to_vector() - h.to_vector()).amax() / scale);

        let j = spatial::jacobian_center_of_mass(model, data, &s.q).unwrap().clone();
        let vcom = *spatial::center_of_mass_velocity(model, data, &s.q, &s.v).unwrap();
        let scale_j = j.abs().column_sum().amax() * amax(&s.v);
        jcom.record(at, (&j * dv(&s.v) - vcom).amax() / scale_j);
        let mass = model.total_mass();
        rows.record(at, (ag.fixed_rows::<3>(0) - &j * mass).amax() / (mass * j.amax()));
        inertia.record(at, (h.linear - vcom * mass).amax() / (mass * scale_j));
    });
    hg.finish();
    jcom.finish();
    rows.finish();
    inertia.finish();
}

#[test]
fn local_world_aligned_jacobian_gives_frame_velocity() {
    let mut worst = Worst::new("J_LWA(frame) v = frame_velocity(LWA), every frame", TIGHT);
    let mut world = Worst::new("J_WORLD(frame) v = frame_velocity(WORLD), every frame", TIGHT);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        let mut jacobian = Matrix6xX::zeros(model.nv());
        spatial::compute_joint_jacobians(model, data, &s.q).unwrap();
        let scale = data.joint_jacobians().abs().column_sum().amax().max(1.0) * amax(&s.v);
        spatial::forward_kinematics_velocity(model, data, &s.q, &s.v).unwrap();
        for (f, frame) in model.frames().iter().enumerate() {
            for (reference, tracker) in [
                (ReferenceFrame::LocalWorldAligned, &mut worst),
                (ReferenceFrame::World, &mut world),
            ] {
                spatial::frame_jacobian(model, data, f, reference, &mut jacobian).unwrap();
                let twist = spatial::frame_velocity(model, data, f, reference).unwrap();
                let error = (&jacobian * dv(&s.v) - twist.to_vector()).amax() / scale;
                tracker.record(format!("{at} {}", frame.name), error);
            }
        }
    });
    worst.finish();
    world.finish();
}

/// Configurations equal up to the sign of each free-flyer quaternion: the largest difference.
fn configuration_distance(model: &Model, q0: &[f64], q1: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for joint in model.joints() {
        let r = joint.idx_q..joint.idx_q + joint.nq();
        let (a, b) = (&q0[r.clone()], &q1[r]);
        let plain =
            |sign: f64| a.iter().zip(b).map(|(x, y)| (x - sign * y).abs()).fold(0.0, f64::max);
        worst = worst.max(match joint.kind {
            JointKind::FreeFlyer => {
                let translation = (0..3).map(|k| (a[k] - b[k]).abs()).fold(0.0, f64::max);
                let rotation =
                    |sign: f64| (3..7).map(|k| (a[k] - sign * b[k]).abs()).fold(0.0, f64::max);
                translation.max(rotation(1.0).min(rotation(-1.0)))
            }
            _ => plain(1.0),
        });
    }
    worst
}

#[test]
fn integrate_and_difference_are_inverse() {
    let mut there_and_back = Worst::new("difference(q0, integrate(q0, v)) = v", TIGHT);
    let mut back_and_there =
        Worst::new("integrate(q0, difference(q0, q1)) = q1 (quaternions up to sign)", TIGHT);
    let mut rng = SmallRng::seed_from_u64(7);
    for_each_state(|case, _, s, at| {
        let model = &case.model;
        // |w| <= sqrt(3) < pi and continuous steps in (-1, 1): inside the domain where
        // log inverts exp.
        let q1 = step(model, &s.q, &s.v, 1.0);
        let mut v = vec![0.0; model.nv()];
        spatial::difference(model, &s.q, &q1, &mut v).unwrap();
        let scale = amax(&s.v) + amax(&s.q);
        there_and_back.record(at, (dv(&v) - dv(&s.v)).amax() / scale);

        let mut q1 = vec![0.0; model.nq()];
        spatial::random_configuration(model, &mut rng, &mut q1).unwrap();
        spatial::difference(model, &s.q, &q1, &mut v).unwrap();
        let back = step(model, &s.q, &v, 1.0);
        back_and_there
            .record(at, configuration_distance(model, &back, &q1) / (amax(&q1) + amax(&v)));
    });
    there_and_back.finish();
    back_and_there.finish();
}

#[test]
fn centroidal_drift_matches_finite_differences() {
    // d/dt hg(q(t), v(t)) = Ag a + dAg v along q(t) = q (+) t v, v(t) = v + t a.
    let mut worst = Worst::new("(hg(t+h) - hg(t-h)) / 2h = Ag a + dAg v", FD);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        if model.total_mass() == 0.0 {
            return;
        }
        let ag = spatial::ccrba(model, data, &s.q, &s.v).unwrap().clone();
        let hg = data.centroidal_momentum().to_vector();
        let drift =
            spatial::centroidal_momentum_drift(model, data, &s.q, &s.v).unwrap().to_vector();
        let analytic = &ag * dv(&s.a) + drift;
        let scale = hg.amax() + analytic.amax() + ag.abs().column_sum().amax();
        let mut data_fd = Data::new(model);
        central(&mut worst, at, |h| {
            let mut hg_at = |t: f64| {
                let (q, v) = (step(model, &s.q, &s.v, t), axpy(&s.v, &s.a, t));
                spatial::ccrba(model, &mut data_fd, &q, &v).unwrap();
                data_fd.centroidal_momentum().to_vector()
            };
            let numeric = (hg_at(h) - hg_at(-h)) / (2.0 * h);
            (numeric - analytic).amax() / scale
        });
    });
    worst.finish();
}

#[test]
fn frame_jacobian_matches_finite_differences() {
    // Along q(t) = q (+) t v: (p(h) - p(-h)) / 2h = J_lin v and
    // log3(R(h) R(-h)^T) / 2h = J_ang v, in LOCAL_WORLD_ALIGNED.
    let mut worst = Worst::new("finite-difference frame motion = J_LWA v, every frame", FD);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        let mut jacobian = Matrix6xX::zeros(model.nv());
        spatial::compute_joint_jacobians(model, data, &s.q).unwrap();
        let scale = data.joint_jacobians().abs().column_sum().amax().max(1.0) * amax(&s.v);
        let placements = |t: f64| {
            let mut d = Data::new(model);
            spatial::forward_kinematics(model, &mut d, &step(model, &s.q, &s.v, t)).unwrap();
            spatial::update_frame_placements(model, &mut d).unwrap();
            d.frame_placements().to_vec()
        };
        let (coarse_plus, coarse_minus) = (placements(10.0 * H), placements(-10.0 * H));
        let (plus, minus) = (placements(H), placements(-H));
        for (f, frame) in model.frames().iter().enumerate() {
            spatial::frame_jacobian(
                model,
                data,
                f,
                ReferenceFrame::LocalWorldAligned,
                &mut jacobian,
            )
            .unwrap();
            let analytic = &jacobian * dv(&s.v);
            central(&mut worst, &format!("{at} {}", frame.name), |h| {
                let (p, m) = if h == H {
                    (&plus[f], &minus[f])
                } else {
                    (&coarse_plus[f], &coarse_minus[f])
                };
                let linear = (p.translation - m.translation) / (2.0 * h);
                let angular =
                    spatial::algebra::log3(&(p.rotation * m.rotation.transpose())) / (2.0 * h);
                let error_lin = (linear - analytic.fixed_rows::<3>(0)).amax();
                let error_ang = (angular - analytic.fixed_rows::<3>(3)).amax();
                error_lin.max(error_ang) / scale
            });
        }
    });
    worst.finish();
}

#[test]
fn power_balance_along_aba() {
    // With no contact, along the ABA motion q(t) = q (+) t v, v(t) = v + t ABA(q, v, tau):
    // d/dt (KE + PE) = v^T tau. Analytically, v^T M a = v^T (tau - nle) and
    // v^T (nle - g) = v^T M' v / 2 (the skew symmetry of M' - 2C, in its energy form).
    let mut power = Worst::new("d(KE + PE)/dt = v . tau along ABA (central differences)", FD);
    let mut analytic = Worst::new("v^T M a = v^T (tau - nle)", TIGHT);
    let mut skew = Worst::new("v^T (nle - g) = v^T (dM/dt) v / 2 (central differences)", FD);
    for_each_state(|case, data, s, at| {
        let model = &case.model;
        // Torques that accelerate the model by O(1): the random torques of the other
        // tests give the light legs of solo12 or the zoo accelerations of 1e3-1e4 rad/s^2,
        // a time scale |v| / |a| of 1e-4 s, on which h^2 |E'''| / 6 is no longer small.
        let tau = spatial::rnea(model, data, &s.q, &s.v, &s.a).unwrap().clone();
        let a = spatial::aba(model, data, &s.q, &s.v, tau.as_slice()).unwrap().clone();
        let v = dv(&s.v);
        let m = mass_matrix(case, data, &s.q);
        let nle = spatial::nonlinear_effects(model, data, &s.q, &s.v).unwrap().clone();
        let g = spatial::generalized_gravity(model, data, &s.q).unwrap().clone();
        let vabs = v.abs();
        let terms = vabs.dot(&(m.abs() * a.abs())) + vabs.dot(&(tau.abs() + nle.abs()));
        analytic.record(at, (v.dot(&(&m * &a)) - v.dot(&(&tau - &nle))).abs() / terms);

        let mut d = Data::new(model);
        let energy_scale = {
            let ke = spatial::kinetic_energy(model, &mut d, &s.q, &s.v).unwrap();
            let pe = spatial::potential_energy(model, &mut d, &s.q).unwrap();
            ke.abs() + pe.abs() + terms
        };
        central(&mut power, at, |h| {
            let mut energy = |t: f64| {
                let (q, vt) = (step(model, &s.q, &s.v, t), axpy(&s.v, a.as_slice(), t));
                spatial::kinetic_energy(model, &mut d, &q, &vt).unwrap()
                    + spatial::potential_energy(model, &mut d, &q).unwrap()
            };
            let rate = (energy(h) - energy(-h)) / (2.0 * h);
            (rate - v.dot(&tau)).abs() / energy_scale
        });
        let coriolis = v.dot(&(&nle - &g));
        let quadratic_scale = vabs.dot(&(m.abs() * &vabs)) + vabs.dot(&(nle.abs() + g.abs()));
        central(&mut skew, at, |h| {
            let mut m_at =
                |t: f64| spatial::crba(model, &mut d, &step(model, &s.q, &s.v, t)).unwrap().clone();
            let dm = (m_at(h) - m_at(-h)) / (2.0 * h);
            (coriolis - 0.5 * v.dot(&(&dm * &v))).abs() / quadratic_scale
        });
    });
    analytic.finish();
    power.finish();
    skew.finish();
}
