# SPDX-License-Identifier: BSD-3-Clause
"""The ParaView representation's defaults are the pipeline's: every default_values of
Plugin/CurviFlowRepresentation.xml that maps onto vtkCurviFlowPipeline (or one of its stages)
equals what a new pipeline holds, except the differences named below with their reason. The
server-manager XML must state its defaults; this test keeps them those of the one place,
vtkCurviFlowPipeline. Exits 1 naming every property that differs.
usage: TestRepresentationDefaults.py REPRESENTATION_XML"""
import sys
import xml.etree.ElementTree as ET

from curviflow import vtkCurviFlowPipeline

# The representation's own choices (property: (its default, why it is not the pipeline's)).
OWN = {
    "TextureSamplingFactor": (2.0, "2 texels per cell until the view sizes the texture"),
    "SliceMode": (4.0, "adaptive clusters keep the GUI interactive (the pipeline: per cell)"),
    "AdvectionBackend": (1.0, "the property offers CPU and GPU; GPU falls back to the CPU"),
    "AdvectionScheme": (1.0, "the property has no automatic choice; MacCormack is the "
                             "pipeline's for noise"),
    "StepsPerFrame": (0.0, "a still picture until asked to animate"),
}


def pipeline_defaults():
    p = vtkCurviFlowPipeline()
    a, m = p.GetAdvection(), p.GetMapper()
    return {
        "AdvectionSteps": [p.GetNumberOfSteps()],
        "BodyLengthsPerStep": [a.GetBodyLengthsPerStep()],
        "TimeStep": [a.GetTimeStep()],
        "AdvectedTexture": [p.GetInitialTexture()],
        "SeedRegion": [1 if p.GetSeedRegion() else 0],
        "SpotDensity": [p.GetSpotDensity()],
        "DyeRadius": [p.GetDyeRadius()],
        "ContinuousInjection": [1 if a.GetContinuousInjection() else 0],
        "TrailLength": [p.GetTrailBodyLengths()],
        "Tau": [m.GetTau()],
        "ClusterSize": list(m.GetClusterSize()),
        "SliceSampleDistance": [m.GetSampleDistance()],
        "TextureOpacity": [p.GetTextureOpacity()],
        "OpacityThreshold": [p.GetOpacityThreshold()],
        "GradientShading": [1 if p.GetShade() else 0],
        "PreIntegration": [1 if p.GetPreIntegration() else 0],
    }


def main():
    root = ET.parse(sys.argv[1]).getroot()
    proxy = root.find(".//RepresentationProxy[@name='CurviFlowTextureAdvectionRepresentation']")
    if proxy is None:
        print("FAIL: no CurviFlowTextureAdvectionRepresentation in", sys.argv[1])
        return 1
    xml = {e.get("name"): [float(v) for v in e.get("default_values").split()]
           for e in proxy if e.get("default_values") and e.tag.endswith("VectorProperty")
           and e.tag != "StringVectorProperty"}
    failures = []
    for name, value in pipeline_defaults().items():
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
