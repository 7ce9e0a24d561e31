//! For tests that need no built FMU: the nominal system from its sources, the .ssd and .ssv
//! files with the model descriptions the linked models generate.

use std::path::{Path, PathBuf};

use fmi2_export::{model_description_xml, Model};
use fmu_airship::fmu::AirshipFmu;
use fmu_sbs::SbsFmu;
use fmu_sensors::SensorsFmu;

use airship_cosim::fmi::ModelDescription;
use airship_cosim::master::{Options, Plan};
use airship_cosim::ssp::{resolve_connections, System};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn model_description<M: Model>() -> ModelDescription {
    ModelDescription::parse(&model_description_xml::<M>(), Path::new(M::MODEL_IDENTIFIER)).unwrap()
}

/// The resources folder every linked model is given (the airship's aerodynamic table).
pub fn resources() -> PathBuf {
    workspace().join("fmu-airship").join("resources")
}

/// The plan of ssp/SystemStructure.ssd flown with the controller `C`.
pub fn plan<C: Model>(options: &Options) -> Plan {
    let system = System::from_file(&workspace().join("ssp").join("SystemStructure.ssd")).unwrap();
    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["airship", "sbs", "sensors", "controller"]);
    let models = [
        model_description::<AirshipFmu>(),
        model_description::<SbsFmu>(),
        model_description::<SensorsFmu>(),
        model_description::<C>(),
    ];
    let models: Vec<&ModelDescription> = models.iter().collect();
    let connections = resolve_connections(&system, &models).unwrap();
    Plan::new(&system, &models, &connections, options).unwrap()
}
