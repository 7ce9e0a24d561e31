//! The system checked against its FMUs' model descriptions, producing what a master needs:
//! connections and parameter values resolved to value references.
//!
//! A connection's connectors must be variables of their FMUs, with the causality their kind
//! says (output -> output, input -> input) and the declared type; both ends must have the
//! same base type. A bound parameter must be a parameter or input of the FMU, of the type
//! its ssv element says. Every error names the component, the connector or parameter, and
//! the file:line it is declared at.

use crate::fmi::{BaseType, Causality, ModelDescription, ScalarVariable, Variability};

use super::error::{Location, Result, SspError};
use super::ssd::{Component, ConnectorKind, System};
use super::ssv::{parse_boolean, ParameterValue};

/// A connection between two FMU variables of the same base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResolvedConnection {
    /// Index of the producing component in `System::components`.
    pub start: usize,
    pub start_vr: u32,
    pub end: usize,
    pub end_vr: u32,
    pub base_type: BaseType,
}

/// A value to set on a component before initialization.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    pub value_reference: u32,
    pub value: ParameterValue,
}

fn at(location: &Location, message: String) -> SspError {
    SspError::At {
        location: location.clone(),
        message,
    }
}

/// Checks every connection of `system` against `models` (one per component, in order) and
/// resolves it.
pub fn resolve_connections(
    system: &System,
    models: &[&ModelDescription],
) -> Result<Vec<ResolvedConnection>> {
    assert_eq!(
        models.len(),
        system.components.len(),
        "one model description per component"
    );
    let mut resolved = Vec::with_capacity(system.connections.len());
    for connection in &system.connections {
        // The .ssd reader has checked that both components and connectors are declared.
        let end_point = |element: &str, connector: &str| -> Result<(usize, &ScalarVariable)> {
            let index = system
                .component_index(element)
                .expect("checked by the .ssd reader");
            let component = &system.components[index];
            let connector = component
                .connector(connector)
                .expect("checked by the .ssd reader");
            let model = models[index];
            let variable = model.variable(&connector.name).map_err(|_| {
                at(
                    &connector.location,
                    format!(
                        "component '{}': connector '{}' is not a variable of its FMU '{}' ({})",
                        component.name, connector.name, model.model_name, component.source
                    ),
                )
            })?;
            let expected = match connector.kind {
                ConnectorKind::Output => Causality::Output,
                _ => Causality::Input,
            };
            if variable.causality != expected {
                return Err(at(
                    &connector.location,
                    format!(
                        "component '{}': connector '{}' is declared {} but the FMU's variable has causality {}",
                        component.name,
                        connector.name,
                        connector.kind.name(),
                        causality_name(variable.causality)
                    ),
                ));
            }
            if let Some(declared) = connector.base_type {
                if declared != variable.base_type {
                    return Err(at(
                        &connector.location,
                        format!(
                            "component '{}': connector '{}' is declared {} but the FMU's variable is {}",
                            component.name,
                            connector.name,
                            declared.name(),
                            variable.base_type.name()
                        ),
                    ));
                }
            }
            Ok((index, variable))
        };
        let (start, output) = end_point(&connection.start_element, &connection.start_connector)?;
        let (end, input) = end_point(&connection.end_element, &connection.end_connector)?;
        if output.base_type != input.base_type {
            return Err(at(
                &connection.location,
                format!(
                    "connection {}.{} -> {}.{}: type mismatch in the FMUs, {} -> {}",
                    connection.start_element,
                    connection.start_connector,
                    connection.end_element,
                    connection.end_connector,
                    output.base_type.name(),
                    input.base_type.name()
                ),
            ));
        }
        resolved.push(ResolvedConnection {
            start,
            start_vr: output.value_reference,
            end,
            end_vr: input.value_reference,
            base_type: output.base_type,
        });
    }
    Ok(resolved)
}

/// The values of `component`'s parameter bindings, in binding and file order (a later value
/// of the same variable wins when they are set in this order).
pub fn binding_assignments(
    component: &Component,
    model: &ModelDescription,
) -> Result<Vec<Assignment>> {
    let mut assignments = Vec::new();
    for binding in &component.parameter_bindings {
        for parameter in &binding.set.parameters {
            let assignment =
                assignment(model, &parameter.name, parameter.value.clone()).map_err(|message| {
                    at(
                        &parameter.location,
                        format!(
                            "component '{}': parameter '{}': {message}",
                            component.name, parameter.name
                        ),
                    )
                })?;
            assignments.push(assignment);
        }
    }
    Ok(assignments)
}

/// A value for variable `name` of `model`, checked to be settable before initialization
/// (a parameter or an input) and of the variable's type. The message names what is wrong.
pub fn assignment(
    model: &ModelDescription,
    name: &str,
    value: ParameterValue,
) -> std::result::Result<Assignment, String> {
    let variable = settable(model, name)?;
    let fits = matches!(
        (variable.base_type, &value),
        (BaseType::Real, ParameterValue::Real(_))
            | (
                BaseType::Integer | BaseType::Enumeration,
                ParameterValue::Integer(_)
            )
            | (BaseType::Boolean, ParameterValue::Boolean(_))
            | (BaseType::String, ParameterValue::String(_))
    );
    if !fits {
        return Err(format!(
            "the FMU's variable is {}, the value is {}",
            variable.base_type.name(),
            value.type_name()
        ));
    }
    Ok(Assignment {
        value_reference: variable.value_reference,
        value,
    })
}

/// Parses `text` as a value for variable `name` of `model` (for `name=value` overrides).
pub fn assignment_from_text(
    model: &ModelDescription,
    name: &str,
    text: &str,
) -> std::result::Result<Assignment, String> {
    let variable = settable(model, name)?;
    let bad = || {
        format!(
            "\"{text}\" is not a valid {} value",
            variable.base_type.name()
        )
    };
    let value = match variable.base_type {
        BaseType::Real => ParameterValue::Real(text.trim().parse().map_err(|_| bad())?),
        BaseType::Integer | BaseType::Enumeration => {
            ParameterValue::Integer(text.trim().parse().map_err(|_| bad())?)
        }
        BaseType::Boolean => ParameterValue::Boolean(parse_boolean(text).ok_or_else(bad)?),
        BaseType::String => ParameterValue::String(text.to_owned()),
    };
    assignment(model, name, value)
}

fn settable<'m>(
    model: &'m ModelDescription,
    name: &str,
) -> std::result::Result<&'m ScalarVariable, String> {
    let variable = model
        .variable(name)
        .map_err(|_| format!("no variable of that name in FMU '{}'", model.model_name))?;
    let settable = matches!(variable.causality, Causality::Parameter | Causality::Input)
        && variable.variability != Variability::Constant;
    if !settable {
        return Err(format!(
            "variable of causality {} cannot be set (only parameters and inputs)",
            causality_name(variable.causality)
        ));
    }
    Ok(variable)
}

fn causality_name(causality: Causality) -> &'static str {
    match causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}
