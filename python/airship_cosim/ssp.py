"""SSP 1.0 reading for the fmpy master: SystemStructure.ssd and .ssv parameter sets.

The same subset and rules as the Rust reader (``cosim/src/ssp``): one flat system of FMU
components, connections from an ``output`` connector to an ``input`` one, at most one source
per input, parameter bindings from .ssv files or inline, ``ssd:DefaultExperiment`` start and
stop, and the Open Simulation Platform annotations ``osp:FixedStepAlgorithm baseStepSize``
(inside ``ssd:DefaultExperiment/ssd:Annotations``) and ``osp:StepSizeHint value`` (inside a
component's ``ssd:Annotations``). Errors name the file and line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from lxml import etree

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
OSP_ANNOTATION_TYPE = "com.opensimulationplatform"


class SspError(Exception):
    """A malformed or unsupported SSP file; the message starts with ``file:line:``."""


def _q(namespace: str, name: str) -> str:
    return f"{{{namespace}}}{name}"


@dataclass
class Parameter:
    name: str
    type: str  # "Real", "Integer", "Boolean", "String"
    value: float | int | bool | str
    where: str  # file:line


@dataclass
class Connector:
    name: str
    kind: str
    type: str | None
    where: str


@dataclass
class Component:
    name: str
    source: str
    connectors: dict[str, Connector]
    parameters: list[Parameter]
    step_size_hint: float | None
    where: str


@dataclass
class Connection:
    start_element: str
    start_connector: str
    end_element: str
    end_connector: str
    where: str


@dataclass
class System:
    file: Path
    name: str
    components: list[Component] = field(default_factory=list)
    connections: list[Connection] = field(default_factory=list)
    start_time: float = 0.0
    stop_time: float | None = None
    base_step: float | None = None

    def component(self, name: str) -> Component | None:
        return next((c for c in self.components if c.name == name), None)


def _parse(path: Path):
    try:
        return etree.parse(str(path)).getroot()
    except etree.XMLSyntaxError as error:
        raise SspError(f"{path}:{error.lineno}: malformed XML: {error.msg}") from None
    except OSError as error:
        raise SspError(f"{path}: {error}") from None


class _Reader:
    def __init__(self, file: Path):
        self.file = file

    def where(self, element) -> str:
        return f"{self.file}:{element.sourceline}"

    def error(self, element, message: str) -> SspError:
        return SspError(f"{self.where(element)}: {message}")

    def required(self, element, name: str) -> str:
        value = element.get(name)
        if value is None:
            tag = etree.QName(element).localname
            raise self.error(element, f"<{tag}> lacks the required attribute '{name}'")
        return value

    def number(self, element, name: str, text: str | None = None) -> float:
        text = self.required(element, name) if text is None else text
        try:
            return float(text)
        except ValueError:
            raise self.error(element, f"attribute {name}=\"{text}\" is not a valid number") from None

    def parameter_set(self, element) -> list[Parameter]:
        if element.get("version") != "1.0":
            raise self.error(element, f"SSP version \"{element.get('version')}\" is not supported (SSP 1.0 only)")
        parameters = []
        for parameter in element.iterfind(f"{_q(SSV, 'Parameters')}/{_q(SSV, 'Parameter')}"):
            name = self.required(parameter, "name")
            typed = next((child for child in parameter if etree.QName(child).namespace == SSV), None)
            if typed is None:
                raise self.error(parameter, f"parameter '{name}' has no value element")
            kind = etree.QName(typed).localname
            text = self.required(typed, "value")
            try:
                value = {
                    "Real": float,
                    "Integer": int,
                    "Boolean": _boolean,
                    "String": str,
                }[kind](text)
            except KeyError:
                raise self.error(typed, f"parameter '{name}': ssv:{kind} is not supported") from None
            except ValueError:
                raise self.error(typed, f"parameter '{name}': \"{text}\" is not a valid {kind}") from None
            parameters.append(Parameter(name, kind, value, self.where(parameter)))
        return parameters


def _boolean(text: str) -> bool:
    if text.strip() in ("true", "1"):
        return True
    if text.strip() in ("false", "0"):
        return False
    raise ValueError(text)


def _osp_annotations(element):
    for annotation in element.iterfind(f"{_q(SSD, 'Annotations')}/{_q(SSC, 'Annotation')}"):
        if annotation.get("type") == OSP_ANNOTATION_TYPE:
            yield annotation


def read_ssv(path: Path) -> list[Parameter]:
    root = _parse(path)
    reader = _Reader(path)
    if root.tag != _q(SSV, "ParameterSet"):
        raise reader.error(root, "root element is not ssv:ParameterSet")
    return reader.parameter_set(root)


def read_ssd(path: Path) -> System:
    """Reads an .ssd and the .ssv files it binds (relative to it), with the structural checks
    of the Rust reader."""
    root = _parse(path)
    reader = _Reader(path)
    if root.tag != _q(SSD, "SystemStructureDescription"):
        raise reader.error(root, "root element is not ssd:SystemStructureDescription")
    if root.get("version") != "1.0":
        raise reader.error(root, f"SSP version \"{root.get('version')}\" is not supported (SSP 1.0 only)")
    system_element = root.find(_q(SSD, "System"))
    if system_element is None:
        raise reader.error(root, "no <ssd:System> element")
    system = System(file=path, name=reader.required(root, "name"))

    for element in system_element.iterfind(f"{_q(SSD, 'Elements')}/*"):
        if element.tag == _q(SSD, "System"):
            raise reader.error(element, "nested systems are not supported")
        if element.tag != _q(SSD, "Component"):
            continue
        name = reader.required(element, "name")
        connectors = {}
        for connector in element.iterfind(f"{_q(SSD, 'Connectors')}/{_q(SSD, 'Connector')}"):
            typed = next((etree.QName(c).localname for c in connector if etree.QName(c).namespace == SSC), None)
            c = Connector(reader.required(connector, "name"), reader.required(connector, "kind"), typed, reader.where(connector))
            if c.name in connectors:
                raise reader.error(connector, f"component '{name}': connector '{c.name}' is declared twice")
            connectors[c.name] = c
        parameters = []
        for binding in element.iterfind(f"{_q(SSD, 'ParameterBindings')}/{_q(SSD, 'ParameterBinding')}"):
            source = binding.get("source")
            if source is not None:
                ssv = path.parent / source
                if not ssv.is_file():
                    raise reader.error(binding, f"parameter set '{source}' not found ({ssv})")
                parameters += read_ssv(ssv)
            else:
                inline = binding.find(f"{_q(SSD, 'ParameterValues')}/{_q(SSV, 'ParameterSet')}")
                if inline is None:
                    raise reader.error(binding, "ParameterBinding has neither a source nor inline values")
                parameters += reader.parameter_set(inline)
        hint = None
        for annotation in _osp_annotations(element):
            found = annotation.find(_q(OSP, "StepSizeHint"))
            if found is not None:
                hint = reader.number(found, "value")
        if system.component(name) is not None:
            raise reader.error(element, f"component name '{name}' is used twice")
        system.components.append(
            Component(name, reader.required(element, "source"), connectors, parameters, hint, reader.where(element))
        )

    inputs_fed = {}
    for element in system_element.iterfind(f"{_q(SSD, 'Connections')}/{_q(SSD, 'Connection')}"):
        c = Connection(
            reader.required(element, "startElement"),
            reader.required(element, "startConnector"),
            reader.required(element, "endElement"),
            reader.required(element, "endConnector"),
            reader.where(element),
        )
        ends = []
        for component_name, connector_name in ((c.start_element, c.start_connector), (c.end_element, c.end_connector)):
            component = system.component(component_name)
            if component is None:
                raise reader.error(element, f"connection names unknown component '{component_name}'")
            if connector_name not in component.connectors:
                raise reader.error(
                    element,
                    f"connection names connector '{connector_name}', which component '{component_name}' does not declare",
                )
            ends.append(component.connectors[connector_name])
        if (ends[0].kind, ends[1].kind) != ("output", "input"):
            raise reader.error(element, "a connection must go from an output to an input")
        if ends[0].type and ends[1].type and ends[0].type != ends[1].type:
            raise reader.error(element, f"type mismatch, {ends[0].type} -> {ends[1].type}")
        key = (c.end_element, c.end_connector)
        if key in inputs_fed:
            raise reader.error(element, f"input {key[0]}.{key[1]} has a second source (first at {inputs_fed[key]})")
        inputs_fed[key] = c.where
        system.connections.append(c)

    experiment = root.find(_q(SSD, "DefaultExperiment"))
    if experiment is not None:
        system.start_time = float(experiment.get("startTime", "0"))
        if experiment.get("stopTime") is not None:
            system.stop_time = reader.number(experiment, "stopTime")
        for annotation in _osp_annotations(experiment):
            algorithm = annotation.find(f"{_q(OSP, 'Algorithm')}/{_q(OSP, 'FixedStepAlgorithm')}")
            if algorithm is not None:
                system.base_step = reader.number(algorithm, "baseStepSize")
    return system
