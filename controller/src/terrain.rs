//! The ground as the robot knows it from its own footholds: the plane through the last
//! place each foot stood, as a robot without a map or a depth camera can know it.
//!
//! Each foot's foothold is where it last bore weight (its centre one radius above the
//! ground). The plane `z = A + B x + C y` (world) through the footholds is fitted by least
//! squares and followed through a first-order filter of the gait's period, so that each
//! touchdown moves it smoothly; [`Terrain`] takes its height below the torso, its slope along
//! the heading and, as the roughness, the largest distance of a foothold from the fit.

use nalgebra::{Matrix3, Vector3};

use crate::state::{LEGS, Terrain};

/// The footholds and the plane through them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FootholdTerrain {
    /// Where each foot's sole last stood on the ground (world), once it has.
    footholds: [Option<Vector3<f64>>; LEGS],
    /// The filtered plane `(A, B, C)` and the time of its last update.
    plane: Option<(Vector3<f64>, f64)>,
    /// The footholds' largest distance from their own fit (m).
    roughness: f64,
}

impl FootholdTerrain {
    /// No footholds yet: [`FootholdTerrain::terrain`] gives flat ground at height 0 until
    /// three feet have stood.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records the feet that bear weight at `time` (s): `feet` are the feet's centres
    /// (world), `radius` their radii, `stance` which of them stand; the plane follows their
    /// fit with `time_constant` (s).
    pub fn update(
        &mut self,
        time: f64,
        time_constant: f64,
        feet: &[Vector3<f64>; LEGS],
        radius: &[f64; LEGS],
        stance: &[bool; LEGS],
    ) {
        // A non-finite foot tells nothing: it would stay in the filtered plane for good.
        let finite = |leg: usize| feet[leg].iter().all(|x| x.is_finite());
        for leg in (0..LEGS).filter(|&l| stance[l] && finite(l)) {
            self.footholds[leg] = Some(feet[leg] - radius[leg] * Vector3::z());
        }
        let Some(fit) = self.fit() else { return };
        self.roughness = self.distance_from(&fit);
        self.plane = Some(match self.plane {
            None => (fit, time),
            Some((plane, last)) => {
                let share = 1.0 - (-(time - last).max(0.0) / time_constant).exp();
                (plane + share * (fit - plane), time)
            }
        });
    }

    /// The terrain below a torso at `position` heading `yaw` (rad).
    pub fn terrain(&self, position: &Vector3<f64>, yaw: f64) -> Terrain {
        let Some((plane, _)) = self.plane else { return Terrain::default() };
        Terrain {
            height: plane.x + plane.y * position.x + plane.z * position.y,
            slope: (plane.y * yaw.cos() + plane.z * yaw.sin()).atan(),
            roughness: self.roughness,
        }
    }

    /// The largest height of a foothold above or below `plane` (m): 0 on a plane, a quarter
    /// of a step's height while one foot of four stands on it.
    fn distance_from(&self, plane: &Vector3<f64>) -> f64 {
        self.footholds
            .iter()
            .flatten()
            .map(|p| (p.z - (plane.x + plane.y * p.x + plane.z * p.y)).abs())
            .fold(0.0, f64::max)
    }

    /// `(A, B, C)` of the least-squares plane, if three or more footholds span it (fitted
    /// about their centroid, for conditioning).
    fn fit(&self) -> Option<Vector3<f64>> {
        let count = self.footholds.iter().flatten().count();
        if count < 3 {
            return None;
        }
        let centroid = self.footholds.iter().flatten().sum::<Vector3<f64>>() / count as f64;
        let (mut normal, mut rhs) = (Matrix3::zeros(), Vector3::zeros());
        for p in self.footholds.iter().flatten() {
            let row = Vector3::new(1.0, p.x - centroid.x, p.y - centroid.y);
            normal += row * row.transpose();
            rhs += row * p.z;
        }
        let [a, b, c] = normal.cholesky()?.solve(&rhs).into();
        Some(Vector3::new(a - b * centroid.x - c * centroid.y, b, c))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn standing_on(heights: [f64; LEGS]) -> FootholdTerrain {
        // FL, FR, RL, RR at the corners of a 1 m by 0.5 m rectangle round the origin.
        let at = [(0.5, 0.25), (0.5, -0.25), (-0.5, 0.25), (-0.5, -0.25)];
        let feet = std::array::from_fn(|l| Vector3::new(at[l].0, at[l].1, heights[l] + 0.03));
        let mut t = FootholdTerrain::new();
        t.update(0.0, 0.5, &feet, &[0.03; LEGS], &[true; LEGS]);
        t
    }

    #[test]
    fn footholds_on_a_slope_give_its_height_and_angle() {
        let rise = 0.1f64;
        let t =
            standing_on([0.2 + 0.5 * rise, 0.2 + 0.5 * rise, 0.2 - 0.5 * rise, 0.2 - 0.5 * rise]);
        let terrain = t.terrain(&Vector3::new(0.0, 0.0, 0.9), 0.0);
        assert!((terrain.height - 0.2).abs() < 1e-12, "{terrain:?}");
        assert!((terrain.slope - rise.atan()).abs() < 1e-12, "{terrain:?}");
        assert!(terrain.roughness < 1e-12, "{terrain:?}");
        // Turned round, the same ground falls ahead.
        let back = t.terrain(&Vector3::zeros(), std::f64::consts::PI);
        assert!((back.slope + rise.atan()).abs() < 1e-12, "{back:?}");
    }

    #[test]
    fn one_foot_up_a_step_shows_as_roughness() {
        let t = standing_on([0.08, 0.0, 0.0, 0.0]);
        let r = t.terrain(&Vector3::zeros(), 0.0).roughness;
        assert!((r - 0.02).abs() < 1e-12, "{r}");
    }

    #[test]
    fn the_plane_follows_new_footholds_over_its_time_constant() {
        let mut t = standing_on([0.0; LEGS]);
        let at = [(0.5, 0.25), (0.5, -0.25), (-0.5, 0.25), (-0.5, -0.25)];
        let raised = std::array::from_fn(|l| Vector3::new(at[l].0, at[l].1, 0.1 + 0.03));
        t.update(0.5, 0.5, &raised, &[0.03; LEGS], &[true; LEGS]);
        let height = t.terrain(&Vector3::zeros(), 0.0).height;
        assert!((height - 0.1 * (1.0 - (-1.0f64).exp())).abs() < 1e-12, "{height}");
    }

    #[test]
    fn without_three_footholds_the_ground_is_taken_flat() {
        let mut t = FootholdTerrain::new();
        let feet = [Vector3::new(0.0, 0.0, 0.5); LEGS];
        t.update(0.0, 0.5, &feet, &[0.0; LEGS], &[true, true, false, false]);
        assert_eq!(t.terrain(&Vector3::zeros(), 0.0), Terrain::default());
    }
}
