# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView representation's defaults are the pipeline's: every default_values of
Plugin/CurviFlowRepresentation.xml equals what a new vtkCurviFlowPipeline holds (the pipeline
proxy's properties: read through the getter of each property's command; the representation's
own: from the pipeline's stages), except the differences named below with their reason. The
server-manager XML must state its defaults; this test keeps them those of the one place,
vtkCurviFlowPipeline. And the ranges: every range or enumeration domain of the pipeline proxy
is the pipeline's, which takes the domain's ends and refuses a value beyond them (the value
stays, and an error names the setting). Exits 1 naming every property that differs.
usage: TestRepresentationDefaults.py REPRESENTATION_XML"""
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import VTK_STRING
from vtkmodules.util.misc import calldata_type
from curviflow import vtkCurviFlowPipeline

# The representation's own choices (property: (its default, why it is not the pipeline's)).
OWN = {
    "SliceMode": (4.0, "adaptive clusters keep the GUI interactive (the pipeline: per cell)"),
    "StepsPerFrame": (0.0, "a still picture until asked to animate"),
    "ShowWalls": (1.0, "the representation draws the body itself (programs draw it with "
                       "AddContext)"),
}


def value_of(getter):
    v = getter()
    return [float(x) for x in v] if isinstance(v, (tuple, list)) else [float(v)]


def numeric_defaults(proxy):
    """{name: (default values, command)} of a proxy's numeric properties."""
    return {e.get("name"): ([float(v) for v in e.get("default_values").split()], e.get("command"))
            for e in proxy if e.get("default_values") and e.tag.endswith("VectorProperty")
            and e.tag != "StringVectorProperty"}


def pipeline_defaults(pipeline_proxy):
    """What a new pipeline holds, for the pipeline proxy's properties (by their commands) and
    for the representation's settings of the pipeline's stages."""
    p = vtkCurviFlowPipeline()
    m = p.GetMapper()
    values = {name: value_of(getattr(p, "G" + command[1:]))
              for name, (_, command) in numeric_defaults(pipeline_proxy).items()}
    values.update({
        "Tau": [m.GetTau()],
        "ScalarOpacityUnitDistance": [p.GetOpacityUnitDistance()],
    })
    return values


def domain_ends(prop):
    """[(low, high)] per component of a property's range or enumeration domain (None: no end),
    and whether it is an integer property; None without such a domain."""
    n = int(prop.get("number_of_elements", "1"))
    integer = prop.tag == "IntVectorProperty"
    for d in prop:
        if d.tag in ("IntRangeDomain", "DoubleRangeDomain"):
            def ends(key):
                v = d.get(key)
                return [float(x) for x in v.split()] if v else [None] * n
            return list(zip(ends("min"), ends("max"))), integer
        if d.tag == "EnumerationDomain":
            values = [float(e.get("value")) for e in d if e.tag == "Entry"]
            if sorted(values) == [0.0, 1.0]:
                return None  # (a choice of two: the pipeline's bool)
            return [(min(values), max(values))] * n, integer
    return None


def range_failures(pipeline_proxy):
    """The pipeline takes each domain's ends and refuses what lies beyond, with an error that
    names the setting."""
    failures = []
    for prop in pipeline_proxy:
        found = domain_ends(prop) if prop.tag.endswith("VectorProperty") else None
        if not found:
            continue
        (ends, integer), name, command = found, prop.get("name"), prop.get("command")
        errors = []

        @calldata_type(VTK_STRING)
        def on_error(_obj, _event, text):
            errors.append(text)

        for end, beyond in ((0, -1), (1, 1)):
            if any(e[end] is None for e in ends):
                continue
            p = vtkCurviFlowPipeline()
            p.AddObserver("ErrorEvent", on_error)
            setter, getter = getattr(p, command), getattr(p, "G" + command[1:])
            at = [e[end] for e in ends]
            step = 1.0 if integer else max(1e-3, 1e-3 * abs(at[0]))
            out = [v + beyond * step for v in at]
            cast = (lambda v: [int(x) for x in v]) if integer else (lambda v: v)
            setter(*cast(at))
            if value_of(getter) != [float(x) for x in cast(at)] or errors:
                failures.append(f"{name}: {at} (the domain's end) not taken: {errors}")
                continue
            setter(*cast(out))
            if value_of(getter) != [float(x) for x in cast(at)]:
                failures.append(f"{name}: {out} (beyond the domain) not refused")
            elif not errors or command[3:] not in errors[-1]:
                failures.append(f"{name}: {out} refused without an error naming {command[3:]}")
            else:
                print(f"{name}: {out} refused:", errors[-1].strip().splitlines()[-1])
            errors.clear()
    return failures


def main():
    root = ET.parse(sys.argv[1]).getroot()
    proxy = root.find(".//RepresentationProxy[@name='CurviFlowTextureAdvectionRepresentation']")
    pipeline = root.find(".//Proxy[@name='CurviFlowPipeline']")
    if proxy is None or pipeline is None:
        print("FAIL: no CurviFlowTextureAdvectionRepresentation or CurviFlowPipeline in",
              sys.argv[1])
        return 1
    xml = {name: v for name, (v, _) in numeric_defaults(proxy).items()}
    xml.update({name: v for name, (v, _) in numeric_defaults(pipeline).items()})
    failures = []
    for name, value in pipeline_defaults(pipeline).items():
        if name in OWN:
            continue
        if name not in xml:
            failures.append(f"{name}: not a property of the representation")
            continue
        if len(xml[name]) != len(value) or any(
                abs(x - float(v)) > 1e-5 * max(1.0, abs(float(v))) for x, v in zip(xml[name], value)):
            failures.append(f"{name}: the XML says {xml[name]}, the pipeline {value}")
        else:
            print(f"{name}: {xml[name]} as the pipeline")
    for name, (value, why) in OWN.items():
        if xml.get(name) != [value]:
            failures.append(f"{name}: {xml.get(name)}, not the representation's own {value}")
        else:
            print(f"{name}: {value}, the representation's own ({why})")
    failures += range_failures(pipeline)
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
