//! Inverse actuator models: requested flows to pump-speed and valve-opening commands
//! (Algorithm 1 lines 13 and 32; paper section 3.2.3).
//!
//! The laws are the ballast system's own (crate fmu-sbs: pump operating point, drain orifice
//! law, fill routing), evaluated with the controller's copy of the sbs parameters, so the
//! controller inverts exactly the plant it commands when the parameters agree.

use crate::ballast_plan::TankLayout;
use fmu_sbs::drain::Drain;
use fmu_sbs::pump::Pump;
use fmu_sbs::tanks::{Tank, Tanks};
use fmu_sbs::{ParamError, Sbs, SbsParams};
use serde::{Deserialize, Serialize};

/// The controller's model of the ballast hydraulics.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hydraulics {
    pump: Pump,
    drain: Drain,
    tanks: [Tank; 3],
    floor_area_m2: f64,
}

impl Hydraulics {
    /// The laws with the given sbs parameters, checked by the sbs's own validation (the
    /// error names the parameter).
    pub fn new(params: &SbsParams) -> Result<Self, ParamError> {
        let sbs = Sbs::new(params.clone())?;
        Ok(Self {
            pump: *sbs.pump(),
            drain: *sbs.drain(),
            tanks: params.tanks,
            floor_area_m2: params.tank_floor_area_m2,
        })
    }

    /// Tank capacities [front, middle, rear] (m^3).
    pub fn capacities_m3(&self) -> [f64; 3] {
        self.tanks.map(|t| t.capacity_m3)
    }

    /// The tanks' reference points [x, z] and capacities, for the ballast plan.
    pub fn tank_layout(&self) -> TankLayout {
        TankLayout {
            positions_m: self.tanks.map(|t| [t.position_m[0], t.position_m[2]]),
            capacities_m3: self.capacities_m3(),
        }
    }

    /// Body x of the front and rear drains (m), the lever arms of their jet reactions.
    pub fn side_drain_x_m(&self) -> [f64; 2] {
        [self.tanks[0].position_m[0], self.tanks[2].position_m[0]]
    }

    /// Water head above a drain valve (m).
    pub fn level_m(&self, volume_m3: f64) -> f64 {
        self.drain.level_m(volume_m3)
    }

    /// Drain flow through the fully open valve at this volume (m^3/s).
    pub fn valve_capacity_m3_s(&self, volume_m3: f64) -> f64 {
        self.drain.flow_m3_s(1.0, volume_m3)
    }

    /// Valve opening in [0, 1] that drains `flow_m3_s` from a tank holding `volume_m3`.
    /// An empty tank gets a closed valve: there is nothing to drain, and opening it would
    /// only wait for water the controller did not ask for.
    pub fn valve_opening(&self, flow_m3_s: f64, volume_m3: f64) -> f64 {
        if self.valve_capacity_m3_s(volume_m3) <= 0.0 {
            return 0.0;
        }
        self.drain.opening_for_flow(flow_m3_s, volume_m3)
    }

    /// Pump speed (rad/s) that takes in `flow_m3_s` against the head of the tanks the sbs
    /// routes the water to (middle first, then the side tanks by `split`), at the present
    /// altitude, attitude and volumes, at most the rated speed (the pump's range). <= 0
    /// gives a stopped pump.
    pub fn pump_speed_rad_s(&self, flow_m3_s: f64, route: &Route) -> f64 {
        self.pump
            .speed_for_flow_rad_s(flow_m3_s, self.receiving_head_m(route))
            .min(self.pump.rated_speed_rad_s)
    }

    /// Speed of a running pump that takes nothing in: `fraction` (< 1) of the speed whose
    /// shut-off head just lifts the water to the receiving tank, so the check valve holds; at
    /// most the rated speed (above the shut-off head of its rated speed it lifts nothing
    /// anyway, and the sbs would clamp the command with a warning).
    pub fn idle_pump_speed_rad_s(&self, fraction: f64, route: &Route) -> f64 {
        let head_m = self.receiving_head_m(route).max(0.0);
        (fraction * self.pump.rated_speed_rad_s * (head_m / self.pump.max_head_m).sqrt()).min(self.pump.rated_speed_rad_s)
    }

    /// Forward model, the sbs's own routing and drain laws: the tank volumes after
    /// `period_s` with `intake_m3_s` coming in (routed by `split`) and the drains at
    /// `openings`, from `volumes_m3` (clamped to the tanks), and the net flow into each tank
    /// (m^3/s).
    pub fn advance_volumes(
        &self,
        volumes_m3: [f64; 3],
        split: f64,
        intake_m3_s: f64,
        openings: [f64; 3],
        period_s: f64,
    ) -> ([f64; 3], [f64; 3]) {
        let capacities = self.capacities_m3();
        let volumes = [0, 1, 2].map(|k| volumes_m3[k].clamp(0.0, capacities[k]));
        let mut tanks = Tanks::new(self.tanks, self.floor_area_m2, volumes);
        let t = tanks.advance(intake_m3_s, split, &self.drain, openings.map(|o| o.clamp(0.0, 1.0)), period_s);
        (tanks.volumes_m3(), [0, 1, 2].map(|k| t.fill_m3_s[k] - t.drain_m3_s[k]))
    }

    /// What a measured operating point of the pump says about the head the model misses
    /// (m, `route.head_correction_m` left out). With water flowing, the static head is the
    /// pump curve at the measured speed and flow less the line friction; with nothing
    /// flowing, it is at least the shut-off head at the measured speed. `steady` says whether
    /// the speed has held still for as long as the flow meter lags: a flow read while the
    /// speed changes belongs to an earlier speed, and is no evidence.
    pub fn intake_head_evidence(&self, route: &Route, pump_speed_rad_s: f64, intake_m3_s: f64, steady: bool) -> HeadEvidence {
        let modelled_m = self.receiving_head_m(&Route { head_correction_m: 0.0, ..*route });
        if intake_m3_s <= 0.0 {
            return HeadEvidence::AtLeast(self.pump.pump_head_m(pump_speed_rad_s, 0.0) - modelled_m);
        }
        if !steady {
            return HeadEvidence::Unusable;
        }
        let static_m = self.pump.pump_head_m(pump_speed_rad_s, intake_m3_s)
            - self.pump.friction_coefficient_s2_m5 * intake_m3_s * intake_m3_s;
        HeadEvidence::Equals(static_m - modelled_m)
    }

    /// Tank floor area A_w (m^2): level = volume / A_w.
    pub fn floor_area_m2(&self) -> f64 {
        self.floor_area_m2
    }

    /// Tank reference points [front, middle, rear] in body axes (m).
    pub fn tank_positions_m(&self) -> [[f64; 3]; 3] {
        self.tanks.map(|t| t.position_m)
    }

    fn receiving_head_m(&self, r: &Route) -> f64 {
        Tanks::new(self.tanks, self.floor_area_m2, r.volumes_m3).receiving_head_m(
            r.split,
            r.altitude_m,
            r.pitch_rad,
            r.roll_rad,
        ) + r.head_correction_m
    }
}

/// Where the intake goes and how high it is lifted: the fill split, the tank volumes
/// (the sbs fills the middle tank first), altitude and attitude, and the head the model
/// misses (learned from the flow meter, `estimation::intake_head`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Route {
    pub split: f64,
    pub volumes_m3: [f64; 3],
    pub altitude_m: f64,
    pub pitch_rad: f64,
    pub roll_rad: f64,
    pub head_correction_m: f64,
}

/// The head correction a measured pump operating point implies (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HeadEvidence {
    /// Water flows: the correction is this.
    Equals(f64),
    /// Nothing flows: the correction is at least this.
    AtLeast(f64),
    /// A flow read while the pump speed changes (the meter lags): nothing learned.
    Unusable,
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmu_sbs::pump::static_head_m;

    #[test]
    fn commands_reproduce_the_requested_flows_through_the_plant_laws() {
        let p = SbsParams::default();
        let h = Hydraulics::new(&p).unwrap();
        let pump = *Sbs::new(p.clone()).unwrap().pump();
        // middle tank half full at 3 m, level: the water goes to the middle tank
        let route = |split, volumes_m3, pitch_rad| Route {
            split,
            volumes_m3,
            altitude_m: 3.0,
            pitch_rad,
            roll_rad: 0.0,
            head_correction_m: 0.0,
        };
        let volumes = [0.0, 0.3, 0.0];
        let speed = h.pump_speed_rad_s(0.012, &route(0.5, volumes, 0.0));
        let head = static_head_m(3.0, p.tanks[1].position_m, 0.0, 0.0, 0.3 / 0.5);
        assert!((pump.flow_m3_s(speed, head) - 0.012).abs() < 1e-12);
        // idling at 0.9 of the shut-off speed: nothing flows, and at 1.0 it just starts
        let idle = h.idle_pump_speed_rad_s(0.9, &route(0.5, volumes, 0.0));
        assert!(idle > 0.0 && pump.flow_m3_s(idle, head) == 0.0);
        let shut_off = h.idle_pump_speed_rad_s(1.0, &route(0.5, volumes, 0.0));
        assert!(pump.flow_m3_s(shut_off * (1.0 + 1e-9), head) < 1e-5);
        // middle full, split all to the front at 5 deg nose up: the front tank's surface
        let volumes = [0.1, 0.6, 0.1];
        let pitch = 5f64.to_radians();
        let speed = h.pump_speed_rad_s(0.012, &route(1.0, volumes, pitch));
        let head = static_head_m(3.0, p.tanks[0].position_m, pitch, 0.0, 0.1 / 0.5);
        assert!((pump.flow_m3_s(speed, head) - 0.012).abs() < 1e-12);
        assert_eq!(h.pump_speed_rad_s(0.0, &route(0.5, volumes, 0.0)), 0.0);
        // 200 m up, above the pump's 120 m shut-off head at rated speed: it is asked for its
        // rated speed, not more
        let high = Route { altitude_m: 200.0, ..route(0.5, volumes, 0.0) };
        assert_eq!(h.pump_speed_rad_s(0.005, &high), SbsParams::default().pump_rated_speed_rad_s);
        assert_eq!(h.idle_pump_speed_rad_s(0.9, &high), SbsParams::default().pump_rated_speed_rad_s);

        // the intake head a measured operating point implies: the plant's pump delivering at
        // 50 m, the controller believing 48.5 m
        let truth = Route { altitude_m: 50.0, ..route(0.5, [0.0, 0.3, 0.0], 0.0) };
        let speed = h.pump_speed_rad_s(0.0025, &truth);
        let head = static_head_m(50.0, p.tanks[1].position_m, 0.0, 0.0, 0.3 / 0.5);
        let flow = pump.flow_m3_s(speed, head);
        let believed = Route { altitude_m: 48.5, ..truth };
        match h.intake_head_evidence(&believed, speed, flow, true) {
            HeadEvidence::Equals(x) => assert!((x - 1.5).abs() < 1e-9, "{x}"),
            other => panic!("{other:?}"),
        }
        // below the shut-off head nothing flows: the correction is at least what the speed
        // proves, which is less than the 1.5 m
        let slow = 0.95 * h.idle_pump_speed_rad_s(1.0, &truth);
        assert_eq!(pump.flow_m3_s(slow, head), 0.0);
        match h.intake_head_evidence(&believed, slow, 0.0, true) {
            HeadEvidence::AtLeast(x) => assert!(x < 1.5 && x > -5.0, "{x}"),
            other => panic!("{other:?}"),
        }
        // a flow read while the speed changes is the meter's lag
        assert_eq!(h.intake_head_evidence(&believed, speed, flow, false), HeadEvidence::Unusable);

        // drains: Q = C_d A_v tau sqrt(2 g h)
        let tau = h.valve_opening(0.01, 0.2);
        let expected = 0.01 / (0.62 * 0.012 * (2.0 * 9.80665 * 0.4f64).sqrt());
        assert!((tau - expected).abs() < 1e-12);
        assert_eq!(h.valve_opening(0.01, 0.0), 0.0);
        assert_eq!(h.valve_opening(1.0, 0.2), 1.0);
        let full_side_tank = 0.62 * 0.012 * (2.0 * 9.80665 * 0.6f64).sqrt();
        assert!((h.valve_capacity_m3_s(0.3) - full_side_tank).abs() < 1e-15);
    }
}
