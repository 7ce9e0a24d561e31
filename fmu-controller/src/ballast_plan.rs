//! The ballast plan of a cargo transfer: from the cargo the load cell weighs, the air at the
//! hover and the ship's design data, the seawater the ship must hold after the transfer, where
//! the ballast system puts it, and whether the climb can reach the 167 m neutral state at the
//! 12 deg trim within the tanks. The design study classifies its designs with the same plan.
//!
//! The routing decides the plan: the sbs fills the middle tank first and only its overflow
//! reaches the side tanks, whose split the controller steers to keep the hover level (the
//! CG under O_b); the climb drains the side tanks only, lightening the ship by the buoyancy it
//! loses on the way up and moving its CG aft until the rest attitude is the target pitch.
//! So the side tanks must receive at the hover what the climb drains from them, and a middle
//! tank that holds all of the water leaves nothing to climb and trim with.

use crate::design::DesignData;
use crate::estimation::mass::{air_masses_kg, AirData};
use crate::physics::RHO_WATER;
use fmu_airship::atmosphere::{isa, LAPSE_RATE_K_M, PRESSURE_EXPONENT};

/// The tanks [front, middle, rear]: reference points [x, z] in body axes (m) and capacities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TankLayout {
    pub positions_m: [[f64; 2]; 3],
    pub capacities_m3: [f64; 3],
}

impl TankLayout {
    fn capacities_kg(&self) -> [f64; 3] {
        self.capacities_m3.map(|v| v * RHO_WATER)
    }
}

/// Why a transfer cannot end in the 167 m neutral state at the target trim.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Feasibility {
    Feasible,
    /// The hover after the transfer needs `water_kg`; the tanks hold `capacity_kg`.
    ExceedsCapacity { water_kg: f64, capacity_kg: f64 },
    /// The side tanks receive `side_water_kg` at the hover (the middle tank takes the rest);
    /// the climb must drain `front_drain_kg` and `rear_drain_kg` from them, more than one of
    /// them holds (a negative remainder is water it would need and does not have).
    TrimUnreachable { side_water_kg: f64, front_drain_kg: f64, rear_drain_kg: f64 },
}

/// The water after the transfer (kg per tank [front, middle, rear]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BallastPlan {
    /// At the hover after the transfer: neutral, middle tank first, level.
    pub hover_kg: [f64; 3],
    /// At the end of the climb: neutral at the target altitude, at the target pitch, drained
    /// from the side tanks only (may be negative or above the hover's: then infeasible).
    pub end_kg: [f64; 3],
    pub feasibility: Feasibility,
}

/// Neutral water (kg) of the ship without cargo in `air`: the displaced air less the
/// structure, the helium and the ballonet air.
pub fn neutral_water_kg(design: &DesignData, air: &AirData) -> f64 {
    let (displaced_kg, ballonet_kg) = air_masses_kg(design, air);
    displaced_kg - design.structure_mass_kg - design.helium_mass_kg - ballonet_kg
}

/// `air` after a climb of `climb_m` through the ISA troposphere's lapse rate (hydrostatic
/// pressure), the lifting gas following the outside air's temperature change.
pub fn air_after_climb(air: &AirData, climb_m: f64) -> AirData {
    let temperature_k = air.outside_air_temperature_k - LAPSE_RATE_K_M * climb_m;
    AirData {
        static_pressure_pa: air.static_pressure_pa * (temperature_k / air.outside_air_temperature_k).powf(PRESSURE_EXPONENT),
        outside_air_temperature_k: temperature_k,
        lifting_gas_temperature_k: air.lifting_gas_temperature_k - LAPSE_RATE_K_M * climb_m,
    }
}

/// The air data of the ISA day at `altitude_m`, the lifting gas at the air's temperature:
/// what a plan made before flight assumes.
pub fn isa_air_data(altitude_m: f64) -> AirData {
    let air = isa(altitude_m);
    AirData {
        static_pressure_pa: air.pressure_pa,
        outside_air_temperature_k: air.temperature_k,
        lifting_gas_temperature_k: air.temperature_k,
    }
}

/// Side-tank water [front, rear] (kg) of `total_kg` that puts the ship's CG on the ray from
/// O_b at `pitch_rad` (x_G = -z_G tan theta, the rest attitude of `law::rest_pitch_rad`
/// without aerodynamic moment), with the structure and `middle_kg` fixed.
fn side_split_kg(design: &DesignData, tanks: &TankLayout, middle_kg: f64, total_kg: f64, pitch_rad: f64) -> [f64; 2] {
    let t = pitch_rad.tan();
    let [front, middle, rear] = tanks.positions_m;
    let [x_s, z_s] = design.structure_cg_m;
    // sum m (x + t z) = 0 over the structure, the middle water and the side water
    // (helium and ballonet air are lumped at O_b)
    let fixed = design.structure_mass_kg * (x_s + t * z_s) + middle_kg * (middle[0] + t * middle[1]);
    let (a_front, a_rear) = (front[0] + t * front[1], rear[0] + t * rear[1]);
    let front_kg = -(fixed + total_kg * a_rear) / (a_front - a_rear);
    [front_kg, total_kg - front_kg]
}

impl BallastPlan {
    /// The plan for `cargo_kg` released at a hover in `hover_air`, climbing `climb_m` to end
    /// at `end_pitch_rad`. The cargo does not enter: it is gone after the transfer, and its
    /// mass is what the ship must take in.
    pub fn new(design: &DesignData, tanks: &TankLayout, hover_air: &AirData, climb_m: f64, end_pitch_rad: f64) -> BallastPlan {
        let capacity_kg = tanks.capacities_kg();
        let water_kg = neutral_water_kg(design, hover_air);
        let end_water_kg = neutral_water_kg(design, &air_after_climb(hover_air, climb_m));
        let middle_kg = water_kg.min(capacity_kg[1]).max(0.0);
        let side_kg = water_kg - middle_kg;
        let [front_kg, rear_kg] = side_split_kg(design, tanks, middle_kg, side_kg, 0.0);
        let [front_end_kg, rear_end_kg] = side_split_kg(design, tanks, middle_kg, end_water_kg - middle_kg, end_pitch_rad);
        let plan = |feasibility| BallastPlan {
            hover_kg: [front_kg, middle_kg, rear_kg],
            end_kg: [front_end_kg, middle_kg, rear_end_kg],
            feasibility,
        };
        let total_kg: f64 = capacity_kg.iter().sum();
        if water_kg > total_kg || front_kg > capacity_kg[0] || rear_kg > capacity_kg[2] {
            return plan(Feasibility::ExceedsCapacity { water_kg, capacity_kg: total_kg });
        }
        let drains_kg = [front_kg - front_end_kg, rear_kg - rear_end_kg];
        let reachable = [front_end_kg, rear_end_kg].iter().all(|&kg| kg >= 0.0) && drains_kg.iter().all(|&kg| kg >= 0.0);
        plan(if reachable {
            Feasibility::Feasible
        } else {
            Feasibility::TrimUnreachable { side_water_kg: side_kg, front_drain_kg: drains_kg[0], rear_drain_kg: drains_kg[1] }
        })
    }

    /// The water the ship holds after the transfer (kg).
    pub fn hover_water_kg(&self) -> f64 {
        self.hover_kg.iter().sum()
    }

    /// The water the ship holds at the end of the climb (kg).
    pub fn end_water_kg(&self) -> f64 {
        self.end_kg.iter().sum()
    }

    /// What the climb drains (kg): the buoyancy lost between the hover and the target.
    pub fn climb_drain_kg(&self) -> f64 {
        self.hover_water_kg() - self.end_water_kg()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::design::tests::nominal;

    const TANKS: TankLayout = TankLayout {
        positions_m: [[10.0, 0.2], [0.0, 0.4], [-10.0, 0.2]],
        capacities_m3: [0.3, 0.6, 0.3],
    };

    fn plan(design: &DesignData, tanks: &TankLayout) -> BallastPlan {
        BallastPlan::new(design, tanks, &isa_air_data(3.0), 164.0, 12f64.to_radians())
    }

    #[test]
    fn the_climb_follows_the_isa_troposphere() {
        let (after, isa_167) = (air_after_climb(&isa_air_data(3.0), 164.0), isa(167.0));
        assert!((after.static_pressure_pa - isa_167.pressure_pa).abs() < 1e-6);
        assert!((after.outside_air_temperature_k - isa_167.temperature_k).abs() < 1e-9);
    }

    #[test]
    fn the_nominal_transfer_is_feasible_with_the_water_the_mission_ends_with() {
        let p = plan(&nominal(), &TANKS);
        assert_eq!(p.feasibility, Feasibility::Feasible);
        // the middle tank full, the rest shared level between the sides
        assert_eq!(p.hover_kg[1], 0.6 * RHO_WATER);
        assert!((p.hover_kg[0] - p.hover_kg[2]).abs() < 1e-9);
        // the nominal mission ends with 965.99 kg at 167 m (its glide's lift holds it about
        // 1 kg up), front 171 kg and rear 184 kg (the glide's moment tilts it too): the
        // static plan is within a few kilograms of both
        let end_kg = p.end_water_kg();
        assert!((end_kg - 966.0).abs() < 5.0, "{end_kg}");
        assert!((p.end_kg[0] - 171.0).abs() < 5.0 && (p.end_kg[2] - 184.0).abs() < 5.0, "{:?}", p.end_kg);
        // the climb drains the buoyancy lost over 164 m, more from the front (nose up)
        assert!((30.0..60.0).contains(&p.climb_drain_kg()), "{}", p.climb_drain_kg());
        assert!(p.hover_kg[0] - p.end_kg[0] > p.hover_kg[2] - p.end_kg[2]);
    }

    #[test]
    fn the_end_state_is_neutral_and_at_the_trim() {
        let design = nominal();
        let p = plan(&design, &TANKS);
        let end_air = air_after_climb(&isa_air_data(3.0), 164.0);
        assert!((p.end_water_kg() - neutral_water_kg(&design, &end_air)).abs() < 1e-9);
        // x_G = -z_G tan(12 deg) of structure and water
        let moment = |k: usize| p.end_kg[k] * TANKS.positions_m[k][0];
        let z_moment = |k: usize| p.end_kg[k] * TANKS.positions_m[k][1];
        let x_moment = moment(0) + moment(1) + moment(2) + design.structure_mass_kg * design.structure_cg_m[0];
        let z_moment = z_moment(0) + z_moment(1) + z_moment(2) + design.structure_mass_kg * design.structure_cg_m[1];
        assert!((x_moment + z_moment * 12f64.to_radians().tan()).abs() < 1e-9);
    }

    /// A design with `cargo_kg` instead of the nominal cargo, the gross mass at the start held
    /// (the design study's ships).
    fn carrying(cargo_kg: f64) -> DesignData {
        let d = nominal();
        DesignData { structure_mass_kg: d.structure_mass_kg + d.cargo_design_mass_kg - cargo_kg, cargo_design_mass_kg: cargo_kg, ..d }
    }

    fn scaled(scale: f64) -> TankLayout {
        TankLayout { capacities_m3: TANKS.capacities_m3.map(|v| v * scale), ..TANKS }
    }

    #[test]
    fn a_cargo_the_tanks_cannot_replace_exceeds_their_capacity() {
        match plan(&carrying(1250.0), &TANKS).feasibility {
            Feasibility::ExceedsCapacity { water_kg, capacity_kg } => {
                assert!(water_kg > 1250.0 && (capacity_kg - 1.2 * RHO_WATER).abs() < 1e-9);
            }
            other => panic!("{other:?}"),
        }
        // tanks a quarter larger hold it
        assert_eq!(plan(&carrying(1250.0), &scaled(1.25)).feasibility, Feasibility::Feasible);
    }

    #[test]
    fn a_light_cargo_in_a_large_middle_tank_leaves_nothing_to_trim_with() {
        // 500 kg of water all go to the 615 kg middle tank: the sides stay empty
        let p = plan(&carrying(500.0), &TANKS);
        match p.feasibility {
            Feasibility::TrimUnreachable { side_water_kg, front_drain_kg, .. } => {
                assert_eq!(side_water_kg, 0.0);
                assert!(front_drain_kg > 0.0);
            }
            other => panic!("{other:?}"),
        }
        // a middle tank small enough passes the water on
        assert_eq!(plan(&carrying(500.0), &scaled(0.6)).feasibility, Feasibility::Feasible);
    }
}
