//! The benchmark states shared with the Pinocchio harness (bench/pinocchio/harness.cpp), and the
//! algorithms timed on them (`ALGORITHMS`, the harness's of the same names).
//!
//! `target/bench/states/<robot>.txt` (under `CARGO_TARGET_DIR` when set): a first line `<urdf path> <nq> <nv> <count>` (the path
//! relative to the repository root), then one line per state holding q, v, a and tau, separated
//! by spaces. q comes from `spatial::random_configuration` and v, a, tau are uniform in [-1, 1],
//! all from a fixed seed, so the file is the same on every run and every machine.

#![allow(dead_code)] // write_states writes the states; the timing benches read them

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use spatial::{Data, Model};

/// One algorithm on one state, returning one number of its output (for `black_box`).
pub type Algorithm = fn(&Model, &mut Data, &State) -> f64;

/// The algorithms timed on both sides, by the keys of bench/README.md's table: each does the same
/// work as bench/pinocchio/harness.cpp's algorithm of that name.
pub const ALGORITHMS: &[(&str, Algorithm)] = &[
    ("fk", |m, d, s| {
        spatial::forward_kinematics_acceleration(m, d, &s.q, &s.v, &s.a).unwrap();
        d.joint_accelerations().last().unwrap().linear.x
    }),
    ("rnea", |m, d, s| spatial::rnea(m, d, &s.q, &s.v, &s.a).unwrap()[0]),
    ("crba", |m, d, s| spatial::crba(m, d, &s.q).unwrap()[(0, 0)]),
    ("aba", |m, d, s| spatial::aba(m, d, &s.q, &s.v, &s.tau).unwrap()[0]),
    ("ccrba", |m, d, s| {
        spatial::ccrba(m, d, &s.q, &s.v).unwrap();
        d.centroidal_momentum().linear.x
    }),
    ("jacobians", |m, d, s| spatial::compute_joint_jacobians(m, d, &s.q).unwrap()[(0, 0)]),
    // The whole matrix dAg (with Ag and hg), as Pinocchio's.
    ("dccrba", |m, d, s| spatial::dccrba(m, d, &s.q, &s.v).unwrap()[(0, 0)]),
    // d tau / dq and d tau / dv; Pinocchio's also fills the upper triangle of M (d tau / da).
    ("rnea_derivatives", |m, d, s| {
        spatial::rnea_derivatives(m, d, &s.q, &s.v, &s.a, None).unwrap().0[(0, 0)]
    }),
    // d ddq / dq, d ddq / dv and the full M^-1 (and ddq), as Pinocchio's.
    ("aba_derivatives", |m, d, s| {
        spatial::aba_derivatives(m, d, &s.q, &s.v, &s.tau, None).unwrap().0[(0, 0)]
    }),
    // d hg / dq, d hdot / dq, d hdot / dv and Ag (and hg), as Pinocchio's.
    ("centroidal_derivatives", |m, d, s| {
        spatial::centroidal_dynamics_derivatives(m, d, &s.q, &s.v, &s.a).unwrap();
        d.dhdot_dq()[(0, 0)]
    }),
];

/// The robots (free-flyer root) and their URDFs, relative to the repository root (Talos
/// through the venv's link to the wheels' prefix, made by scripts/venv).
pub const ROBOTS: [(&str, &str); 5] = [
    ("solo12", "oracle-tests/urdf/solo12.urdf"),
    ("hyq", "oracle-tests/urdf/hyq.urdf"),
    ("anymal_c", "oracle-tests/urdf/anymal_c.urdf"),
    (
        "talos",
        "oracle-tests/.venv/cmeel.prefix/share/example-robot-data/robots/talos_data/robots/talos_full_v2.urdf",
    ),
    ("vehicle", "models/vehicle.urdf"),
];
pub const COUNT: usize = 100;
const SEED: u64 = 20_260_101;

/// One state, each vector of its own length (nq, nv, nv, nv).
pub struct State {
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub tau: Vec<f64>,
}

pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Cargo's target directory: `CARGO_TARGET_DIR` when set (a relative one taken from the
/// repository root; scripts/bench-compare exports an absolute one), else the workspace's `target/`.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => repo_root().join(dir),
        _ => repo_root().join("target"),
    }
}

pub fn states_path(robot: &str) -> PathBuf {
    target_dir().join("bench/states").join(format!("{robot}.txt"))
}

/// Draws the states of one robot and writes its file.
pub fn write(robot_index: usize) -> Result<PathBuf, Box<dyn std::error::Error>> {
    let (robot, urdf) = ROBOTS[robot_index];
    let model = spatial::urdf::from_path(repo_root().join(urdf), spatial::urdf::Root::FreeFlyer)?;
    let (nq, nv) = (model.nq(), model.nv());
    let mut rng = rand::rngs::SmallRng::seed_from_u64(SEED + robot_index as u64);
    let mut text = format!("{urdf} {nq} {nv} {COUNT}\n");
    let mut q = vec![0.0; nq];
    for _ in 0..COUNT {
        spatial::random_configuration(&model, &mut rng, &mut q)?;
        let rest = (0..3 * nv).map(|_| rng.random_range(-1.0..=1.0));
        let line: Vec<String> = q.iter().copied().chain(rest).map(|x| x.to_string()).collect();
        writeln!(text, "{}", line.join(" "))?;
    }
    let path = states_path(robot);
    std::fs::create_dir_all(path.parent().unwrap())?;
    std::fs::write(&path, text)?;
    Ok(path)
}

/// Reads one robot's file: its model (the URDF the file names, with a free-flyer root) and the
/// states.
pub fn read(robot: &str) -> Result<(Model, Vec<State>), Box<dyn std::error::Error>> {
    let path = states_path(robot);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e} (run scripts/bench-compare, or `cargo bench -p spatial --bench write_states`)", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty states file")?.split_whitespace().collect();
    let [urdf, nq, nv, count] = header[..] else {
        return Err(format!("bad header in {}", path.display()).into());
    };
    let (nq, nv, count): (usize, usize, usize) = (nq.parse()?, nv.parse()?, count.parse()?);
    let mut states = Vec::with_capacity(count);
    for line in lines.take(count) {
        let x = line.split_whitespace().map(str::parse).collect::<Result<Vec<f64>, _>>()?;
        if x.len() != nq + 3 * nv {
            return Err(format!(
                "a state line of {} has {} numbers, not {}",
                path.display(),
                x.len(),
                nq + 3 * nv
            )
            .into());
        }
        let (q, rest) = x.split_at(nq);
        let (v, rest) = rest.split_at(nv);
        let (a, tau) = rest.split_at(nv);
        states.push(State { q: q.to_vec(), v: v.to_vec(), a: a.to_vec(), tau: tau.to_vec() });
    }
    if states.len() != count {
        return Err(format!("{} has {} states, not {count}", path.display(), states.len()).into());
    }
    let model = spatial::urdf::from_path(repo_root().join(urdf), spatial::urdf::Root::FreeFlyer)?;
    Ok((model, states))
}
