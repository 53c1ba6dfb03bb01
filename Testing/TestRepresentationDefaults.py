# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView representation's defaults are the pipeline's: every default_values of
Plugin/CurviFlowRepresentation.xml equals what a new vtkCurviFlowPipeline holds (the pipeline
proxy's properties: read through the getter of each property's command; the representation's
own: from the pipeline's stages), except the differences named below with their reason. The
server-manager XML must state its defaults; this test keeps them those of the one place,
vtkCurviFlowPipeline. Exits 1 naming every property that differs.
usage: TestRepresentationDefaults.py REPRESENTATION_XML"""
import sys
import xml.etree.ElementTree as ET

from curviflow import vtkCurviFlowPipeline

# The representation's own choices (property: (its default, why it is not the pipeline's)).
OWN = {
    "TextureSamplingFactor": (2.0, "2 texels per cell (0, from the view, on request)"),
    "SliceMode": (4.0, "adaptive clusters keep the GUI interactive (the pipeline: per cell)"),
    "AdvectionBackend": (1.0, "the property offers CPU and GPU; GPU falls back to the CPU"),
    "AdvectionScheme": (1.0, "the property has no automatic choice; MacCormack is the "
                             "pipeline's for noise"),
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
    })
    return values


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
    for f in failures:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
