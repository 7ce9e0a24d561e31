//! The three ballast tanks: geometry, fill routing and the volume integration that keeps
//! every volume in [0, capacity] while conserving water exactly.
//!
//! Routing (SPEC section 6 leaves the split to us): the pump delivers to the middle tank
//! until it is full; the flow it can no longer take goes to the front tank with the fraction
//! `split` (the fill-split input, in [0, 1]) and to the rear tank with `1 - split`, so the
//! controller trims pitch while filling. When a side tank is full its share is redirected to
//! the other side tank (float valve); when both are full the excess leaves overboard through
//! the overflow. A redirect or an overflow is a capacity-saturation event: pump water that
//! could not be stored where it was routed.

use crate::drain::Drain;
use crate::pump::Tilt;
use serde::{Deserialize, Serialize};

/// Tank index in every per-tank array: front, middle, rear.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum TankId {
    Front = 0,
    Middle = 1,
    Rear = 2,
}

impl TankId {
    pub const ALL: [TankId; 3] = [TankId::Front, TankId::Middle, TankId::Rear];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        match self {
            TankId::Front => "front",
            TankId::Middle => "middle",
            TankId::Rear => "rear",
        }
    }
}

/// A tank's reference point (floor, where its water is lumped; body axes FRD from O_b) and
/// capacity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tank {
    pub position_m: [f64; 3],
    pub capacity_m3: f64,
}

/// SPEC section 5: front [10, 0, 0.2], middle [0, 0, 0.4], rear [-10, 0, 0.2] m;
/// 0.3 / 0.6 / 0.3 m^3.
pub const DEFAULT_TANKS: [Tank; 3] = [
    Tank {
        position_m: [10.0, 0.0, 0.2],
        capacity_m3: 0.3,
    },
    Tank {
        position_m: [0.0, 0.0, 0.4],
        capacity_m3: 0.6,
    },
    Tank {
        position_m: [-10.0, 0.0, 0.2],
        capacity_m3: 0.3,
    },
];

/// One tank over one internal step of length h: mean rates and the new volume.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VolumeStep {
    pub volume_m3: f64,
    /// Mean drain outflow over the step.
    pub outflow_m3_s: f64,
    /// Mean inflow that did not fit below the capacity.
    pub overflow_m3_s: f64,
    /// Mean over the step of the outflow times its jet speed (m^4/s^2): the jet's momentum
    /// flux per unit density, as paper eq. 4 needs it.
    pub jet_momentum_m4_s2: f64,
}

/// Advances dV/dt = q_in - kappa sqrt(V) over `h_s` with constant q_in and kappa; the jet
/// leaves at `jet_speed_per_root_volume` sqrt(V) (sqrt(2 g / A_w) sqrt(V) = sqrt(2 g h)).
///
/// Trapezoidal rule with the outflow taken as kappa (sqrt(V) + sqrt(V_new)) / 2, solved in
/// closed form as a quadratic in sqrt(V_new). For pure drainage it reproduces the exact
/// Torricelli solution sqrt(V_new) = sqrt(V) - kappa h / 2 (and empties the tank exactly when
/// that reaches zero); with inflow it is second order. The new volume is then formed from the
/// mean rates, V_new = V + h (q_in - q_out - q_over), so the water moved is exactly what the
/// rates report.
///
/// With sqrt(V) linear in time over the step, as the scheme takes it, the jet momentum flux
/// kappa sqrt(V) c sqrt(V) (c = `jet_speed_per_root_volume`) has the mean
/// kappa c (s^2 + s s_new + s_new^2) / 3, s = sqrt(V): for pure drainage this is the exact
/// (2/3) c (s^3 - s_new^3) / h, also when the tank empties within the step (s_new = 0 at
/// t = 2 s / kappa). Inflow through an emptied tank leaves at zero head and adds no momentum.
///
/// Neither inflow nor an open drain: the volume stays, and the arithmetic is skipped (it
/// would give the same bits).
pub fn advance_volume(
    volume_m3: f64,
    capacity_m3: f64,
    inflow_m3_s: f64,
    kappa: f64,
    jet_speed_per_root_volume: f64,
    h_s: f64,
) -> VolumeStep {
    if inflow_m3_s == 0.0 && kappa == 0.0 {
        return VolumeStep {
            volume_m3,
            outflow_m3_s: 0.0,
            overflow_m3_s: 0.0,
            jet_momentum_m4_s2: 0.0,
        };
    }
    let available_m3 = volume_m3 + h_s * inflow_m3_s;
    let a = 0.5 * h_s * kappa;
    let s = volume_m3.sqrt();
    let c = available_m3 - a * s;
    let empties = VolumeStep {
        volume_m3: 0.0,
        outflow_m3_s: available_m3 / h_s,
        overflow_m3_s: 0.0,
        jet_momentum_m4_s2: 2.0 / 3.0 * jet_speed_per_root_volume * s * volume_m3 / h_s,
    };
    if c <= 0.0 {
        return empties;
    }
    let s_new = 2.0 * c / (a + (a * a + 4.0 * c).sqrt());
    let outflow_m3_s = kappa * 0.5 * (s + s_new);
    let volume_new_m3 = available_m3 - h_s * outflow_m3_s;
    if volume_new_m3 < 0.0 {
        // Only reachable through rounding when the tank empties at the end of the step.
        return empties;
    }
    let jet_momentum_m4_s2 =
        kappa * jet_speed_per_root_volume * (volume_m3 + s * s_new + s_new * s_new) / 3.0;
    if volume_new_m3 > capacity_m3 {
        return VolumeStep {
            volume_m3: capacity_m3,
            outflow_m3_s,
            overflow_m3_s: (volume_new_m3 - capacity_m3) / h_s,
            jet_momentum_m4_s2,
        };
    }
    VolumeStep {
        volume_m3: volume_new_m3,
        outflow_m3_s,
        overflow_m3_s: 0.0,
        jet_momentum_m4_s2,
    }
}

/// Mean flows of one internal step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Transfer {
    /// Pump water stored in each tank.
    pub fill_m3_s: [f64; 3],
    pub drain_m3_s: [f64; 3],
    /// Mean jet momentum flux per unit density of each drain (see [`VolumeStep`]).
    pub jet_momentum_m4_s2: [f64; 3],
    /// Pump water spilled overboard because every tank it could go to was full.
    pub overflow_m3_s: f64,
    /// A full side tank's share went to the other side tank.
    pub redirected: bool,
}

impl Transfer {
    /// Pump water that did not end up where the routing sent it.
    pub fn capacity_saturated(&self) -> bool {
        self.redirected || self.overflow_m3_s > 0.0
    }
}

/// Water state of the three tanks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tanks {
    pub tanks: [Tank; 3],
    pub floor_area_m2: f64,
    volumes_m3: [f64; 3],
}

impl Tanks {
    /// Tanks with the given initial volumes (the caller has checked 0 <= V <= capacity).
    pub fn new(tanks: [Tank; 3], floor_area_m2: f64, volumes_m3: [f64; 3]) -> Tanks {
        Tanks {
            tanks,
            floor_area_m2,
            volumes_m3,
        }
    }

    pub fn volumes_m3(&self) -> [f64; 3] {
        self.volumes_m3
    }

    pub fn levels_m(&self) -> [f64; 3] {
        self.volumes_m3.map(|v| v / self.floor_area_m2)
    }

    pub fn is_full(&self, id: TankId) -> bool {
        let i = id.index();
        self.volumes_m3[i] >= self.tanks[i].capacity_m3
    }

    /// Tanks that take pump water now under the routing rule (see the module docs). When all
    /// are full the middle tank's overflow outlet is the receiving surface.
    pub fn receiving(&self, split: f64) -> [bool; 3] {
        let middle = [false, true, false];
        if !self.is_full(TankId::Middle) {
            return middle;
        }
        let room_front = !self.is_full(TankId::Front);
        let room_rear = !self.is_full(TankId::Rear);
        let wants_front = split > 0.0;
        let wants_rear = split < 1.0;
        let front = room_front && (wants_front || !(wants_rear && room_rear));
        let rear = room_rear && (wants_rear || !(wants_front && room_front));
        if front || rear {
            [front, false, rear]
        } else {
            middle
        }
    }

    /// Static head the pump works against: the highest receiving water surface above the
    /// sea (the distribution valves throttle the lower branch to hold the split).
    pub fn receiving_head_m(
        &self,
        split: f64,
        altitude_m: f64,
        pitch_rad: f64,
        roll_rad: f64,
    ) -> f64 {
        let ports = self.port_altitudes_m(altitude_m, &Tilt::new(pitch_rad, roll_rad));
        self.receiving_head_above_m(split, &ports)
    }

    /// Altitude above the sea of each tank's reference point (the first two terms of
    /// [`crate::pump::static_head_m`]), for an attitude held over a step.
    pub fn port_altitudes_m(&self, altitude_m: f64, tilt: &Tilt) -> [f64; 3] {
        self.tanks
            .map(|t| altitude_m + tilt.height_above_origin_m(t.position_m))
    }

    /// [`Tanks::receiving_head_m`] from the port altitudes: port altitude + level of the
    /// highest receiving tank.
    pub fn receiving_head_above_m(&self, split: f64, port_altitudes_m: &[f64; 3]) -> f64 {
        let receiving = self.receiving(split);
        let levels = self.levels_m();
        TankId::ALL
            .iter()
            .filter(|id| receiving[id.index()])
            .map(|id| port_altitudes_m[id.index()] + levels[id.index()])
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Advances all volumes over `h_s` with pump flow `pump_m3_s` routed by `split` and each
    /// drain at `openings` (held over the step), and returns the mean flows.
    pub fn advance(
        &mut self,
        pump_m3_s: f64,
        split: f64,
        drain: &Drain,
        openings: [f64; 3],
        h_s: f64,
    ) -> Transfer {
        let v = self.volumes_m3;
        let jet_speed_per_root_volume = drain.jet_speed_per_root_volume();
        let kappa = drain.torricelli_coefficients(openings);
        let step = |id: TankId, inflow_m3_s: f64| {
            let i = id.index();
            advance_volume(
                v[i],
                self.tanks[i].capacity_m3,
                inflow_m3_s,
                kappa[i],
                jet_speed_per_root_volume,
                h_s,
            )
        };
        let middle = step(TankId::Middle, pump_m3_s);
        let to_front = split * middle.overflow_m3_s;
        let to_rear = middle.overflow_m3_s - to_front;
        let mut front = step(TankId::Front, to_front);
        let mut rear = step(TankId::Rear, to_rear);
        let mut fill_front_m3_s = to_front - front.overflow_m3_s;
        let mut fill_rear_m3_s = to_rear - rear.overflow_m3_s;
        let mut redirected = false;
        let spilled_m3_s;
        if front.overflow_m3_s > 0.0 && rear.overflow_m3_s == 0.0 {
            // Front full: its share goes to the rear; whatever the rear cannot take spills.
            rear = step(TankId::Rear, to_rear + front.overflow_m3_s);
            fill_rear_m3_s = to_rear + front.overflow_m3_s - rear.overflow_m3_s;
            spilled_m3_s = rear.overflow_m3_s;
            redirected = true;
        } else if rear.overflow_m3_s > 0.0 && front.overflow_m3_s == 0.0 {
            front = step(TankId::Front, to_front + rear.overflow_m3_s);
            fill_front_m3_s = to_front + rear.overflow_m3_s - front.overflow_m3_s;
            spilled_m3_s = front.overflow_m3_s;
            redirected = true;
        } else {
            spilled_m3_s = front.overflow_m3_s + rear.overflow_m3_s;
        }
        self.volumes_m3 = [front.volume_m3, middle.volume_m3, rear.volume_m3];
        Transfer {
            fill_m3_s: [
                fill_front_m3_s,
                pump_m3_s - middle.overflow_m3_s,
                fill_rear_m3_s,
            ],
            drain_m3_s: [front.outflow_m3_s, middle.outflow_m3_s, rear.outflow_m3_s],
            jet_momentum_m4_s2: [
                front.jet_momentum_m4_s2,
                middle.jet_momentum_m4_s2,
                rear.jet_momentum_m4_s2,
            ],
            overflow_m3_s: spilled_m3_s,
            redirected,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pump::static_head_m;
    use approx::assert_relative_eq;

    const DRAIN: Drain = Drain {
        discharge_coefficient: 0.62,
        valve_area_m2: 0.012,
        tank_floor_area_m2: 0.5,
    };

    #[test]
    fn full_side_tank_drains_in_the_torricelli_time() {
        // T = 2 sqrt(V0) / kappa = 2 A_w h0 / (C_d A_v sqrt(2 g h0)) = 23.5086 s for tau = 1.
        let kappa = DRAIN.torricelli_coefficient(1.0);
        let t_analytic = 2.0 * 0.3f64.sqrt() / kappa;
        assert!((t_analytic - 23.5086).abs() < 1e-4, "{t_analytic}");
        let h = 0.01;
        let (mut v, mut t, mut drained) = (0.3, 0.0, 0.0);
        while v > 0.0 {
            let s = advance_volume(v, 0.3, 0.0, kappa, DRAIN.jet_speed_per_root_volume(), h);
            drained += s.outflow_m3_s * h;
            v = s.volume_m3;
            t += h;
        }
        assert!((t - t_analytic).abs() <= h + 1e-9, "{t} vs {t_analytic}");
        assert!((t - t_analytic).abs() / t_analytic < 0.005);
        assert_relative_eq!(drained, 0.3, max_relative = 1e-12);
    }

    #[test]
    fn pure_drainage_step_is_the_exact_torricelli_solution() {
        let kappa = DRAIN.torricelli_coefficient(0.37);
        let s = advance_volume(
            0.21,
            0.3,
            0.0,
            kappa,
            DRAIN.jet_speed_per_root_volume(),
            0.5,
        );
        assert_relative_eq!(
            s.volume_m3.sqrt(),
            0.21f64.sqrt() - 0.25 * kappa,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            s.volume_m3,
            0.21 - 0.5 * s.outflow_m3_s,
            max_relative = 1e-12
        );
    }

    #[test]
    fn drain_jet_momentum_is_the_exact_integral_at_any_step() {
        // int Q v_rel dt = int kappa sqrt(V) c sqrt(V) dt with d sqrt(V)/dt = -kappa/2:
        // (2/3) c V0^(3/2) for a tank drained empty, whatever the step and the emptying time.
        let c = DRAIN.jet_speed_per_root_volume();
        let exact = 2.0 / 3.0 * c * 0.3f64.powf(1.5);
        for (opening, h) in [(1.0, 0.01), (0.37, 0.5), (1.0, 7.0)] {
            let kappa = DRAIN.torricelli_coefficient(opening);
            let (mut v, mut momentum) = (0.3, 0.0);
            while v > 0.0 {
                let s = advance_volume(v, 0.3, 0.0, kappa, c, h);
                momentum += s.jet_momentum_m4_s2 * h;
                v = s.volume_m3;
            }
            assert_relative_eq!(momentum, exact, max_relative = 1e-12);
        }
    }

    #[test]
    fn filling_against_an_open_drain_settles_at_the_balance_level() {
        // dV/dt = q - kappa sqrt(V) = 0 at V* = (q / kappa)^2.
        let kappa = DRAIN.torricelli_coefficient(1.0);
        let q = 0.015;
        let v_star = (q / kappa).powi(2);
        let mut v = 0.0;
        for _ in 0..60_000 {
            let s = advance_volume(v, 0.6, q, kappa, DRAIN.jet_speed_per_root_volume(), 0.01);
            assert_relative_eq!(
                s.volume_m3,
                v + 0.01 * (q - s.outflow_m3_s),
                max_relative = 1e-12,
                epsilon = 1e-15
            );
            v = s.volume_m3;
        }
        assert_relative_eq!(v, v_star, max_relative = 1e-9);
    }

    fn run(tanks: &mut Tanks, pump: f64, split: f64, seconds: f64) -> (Transfer, bool, f64) {
        let h = 0.01;
        let mut any_saturation = false;
        let mut spilled = 0.0;
        let mut last = Transfer::default();
        for _ in 0..(seconds / h).round() as usize {
            let before: f64 = tanks.volumes_m3().iter().sum();
            last = tanks.advance(pump, split, &DRAIN, [0.0; 3], h);
            let after: f64 = tanks.volumes_m3().iter().sum();
            let stored: f64 = last.fill_m3_s.iter().sum();
            assert_relative_eq!(stored + last.overflow_m3_s, pump, max_relative = 1e-12);
            assert_relative_eq!(
                after - before,
                h * stored,
                max_relative = 1e-9,
                epsilon = 1e-15
            );
            for (v, t) in tanks.volumes_m3().iter().zip(tanks.tanks.iter()) {
                assert!(*v >= 0.0 && *v <= t.capacity_m3);
            }
            any_saturation |= last.capacity_saturated();
            spilled += h * last.overflow_m3_s;
        }
        (last, any_saturation, spilled)
    }

    #[test]
    fn middle_fills_first_then_the_split_then_redirect_then_overflow() {
        let mut tanks = Tanks::new(DEFAULT_TANKS, 0.5, [0.0; 3]);
        assert_eq!(tanks.receiving(0.8), [false, true, false]);
        // 0.02 m^3/s for 25 s: middle only, 0.5 m^3.
        let (t, sat, _) = run(&mut tanks, 0.02, 0.8, 25.0);
        assert!(!sat);
        assert_eq!(t.fill_m3_s, [0.0, 0.02, 0.0]);
        assert_relative_eq!(tanks.volumes_m3()[1], 0.5, max_relative = 1e-9);
        // 10 s more: the middle fills at 30 s, then 80 % front, 20 % rear.
        let (t, sat, _) = run(&mut tanks, 0.02, 0.8, 10.0);
        assert!(!sat);
        assert!(tanks.is_full(TankId::Middle));
        assert_eq!(tanks.receiving(0.8), [true, false, true]);
        assert_relative_eq!(t.fill_m3_s[0], 0.016, max_relative = 1e-9);
        assert_relative_eq!(tanks.volumes_m3()[0], 0.08, max_relative = 1e-6);
        assert_relative_eq!(tanks.volumes_m3()[2], 0.02, max_relative = 1e-6);
        // Front fills after another 13.75 s; then everything goes to the rear (a redirect).
        let (t, sat, spilled) = run(&mut tanks, 0.02, 0.8, 20.0);
        assert!(sat && t.redirected && spilled == 0.0);
        assert!(tanks.is_full(TankId::Front));
        assert_eq!(tanks.receiving(0.8), [false, false, true]);
        assert_relative_eq!(t.fill_m3_s[2], 0.02, max_relative = 1e-9);
        // All full: the pump water spills overboard.
        let (t, sat, spilled) = run(&mut tanks, 0.02, 0.8, 30.0);
        assert!(sat);
        assert_eq!(tanks.receiving(0.8), [false, true, false]);
        assert_relative_eq!(t.overflow_m3_s, 0.02, max_relative = 1e-9);
        let total_capacity = 1.2;
        assert_relative_eq!(
            spilled,
            0.02 * (25.0 + 10.0 + 20.0 + 30.0) - total_capacity,
            max_relative = 1e-6
        );
        assert_relative_eq!(
            tanks.volumes_m3().iter().sum::<f64>(),
            total_capacity,
            max_relative = 1e-12
        );
    }

    #[test]
    fn receiving_head_is_the_highest_receiving_surface() {
        let tanks = Tanks::new(DEFAULT_TANKS, 0.5, [0.1, 0.6, 0.2]);
        let theta = 0.1;
        let head = tanks.receiving_head_m(0.5, 3.0, theta, 0.0);
        let front = static_head_m(3.0, [10.0, 0.0, 0.2], theta, 0.0, 0.2);
        let rear = static_head_m(3.0, [-10.0, 0.0, 0.2], theta, 0.0, 0.4);
        assert!(front > rear);
        assert_eq!(head, front);
        assert_eq!(tanks.receiving_head_m(0.0, 3.0, theta, 0.0), rear);
        let empty = Tanks::new(DEFAULT_TANKS, 0.5, [0.0; 3]);
        assert_relative_eq!(
            empty.receiving_head_m(0.5, 3.0, 0.0, 0.0),
            2.6,
            max_relative = 1e-12
        );
    }
}
