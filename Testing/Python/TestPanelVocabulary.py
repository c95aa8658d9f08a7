"""The ParaView panel (Plugin/GlobalCube.xml) speaks the filters' vocabulary (Core/Settings.h):
every property's default is the C++ default, every enumeration lists the choices of the setting
with their numbers and names, and the ranges are the settings' limits.

    /usr/bin/python3 TestPanelVocabulary.py GlobalCube.xml   (globalcube on PYTHONPATH)
"""
import sys
import xml.etree.ElementTree as ElementTree

import globalcube

problems = []


def check(condition, message):
    if not condition:
        problems.append(message)


def parse(text, kind):
    return [kind(value) for value in text.split()]


# Names of the settings whose choices the filter names (vtkGlobalCubeRadiosity.Get<Setting>Name).
NAMED_CHOICES = {"Backend", "Device", "Acceleration", "DirectLight", "Accuracy"}
# Ranges that are limits of Settings.h (vtkGlobalCubeRadiosity.GetMaximum<Property>).
LIMITED = {"FrameBufferSize", "FinalGathers", "GatherLevels", "GatherFootprint"}

tree = ElementTree.parse(sys.argv[1])
for proxy in tree.iter("SourceProxy"):
    algorithm = getattr(globalcube, proxy.get("class"))()
    for element in proxy:
        command = element.get("command")
        defaults = element.get("default_values")
        if element.tag not in ("IntVectorProperty", "DoubleVectorProperty") or not command:
            continue
        name = element.get("name")
        getter = getattr(algorithm, "G" + command[1:])
        kind = int if element.tag == "IntVectorProperty" else float
        check(parse(defaults, kind) == [kind(getter())],
              "%s.%s: the panel's default %s is not the filter's %s" % (
                  proxy.get("name"), name, defaults, getter()))
        enumeration = element.find("EnumerationDomain")
        if name in NAMED_CHOICES:
            check(enumeration is not None, "%s has no enumeration" % name)
            names = getattr(type(algorithm), "Get%sName" % name)
            entries = [(int(entry.get("value")), entry.get("text"))
                       for entry in enumeration.iter("Entry")]
            expected = []
            while names(len(expected)) is not None:
                expected.append((len(expected), names(len(expected))))
            check(entries == expected,
                  "%s: the panel lists %s, the settings %s" % (name, entries, expected))
        if name in LIMITED:
            limits = element.find("IntRangeDomain" if kind is int else "DoubleRangeDomain")
            maximum = getattr(type(algorithm), "GetMaximum%s" % name)()
            check(limits is not None and kind(limits.get("max")) == maximum,
                  "%s: the panel's maximum is not the settings' %s" % (name, maximum))

# Every enumeration of the filter's panel is one of the named settings (no hand-kept list).
radiosity = next(p for p in tree.iter("SourceProxy") if p.get("name") == "GlobalCubeRadiosity")
enumerated = {e.get("name") for e in radiosity if e.find("EnumerationDomain") is not None}
check(enumerated == NAMED_CHOICES, "enumerations %s are not %s" % (enumerated, NAMED_CHOICES))

for problem in problems:
    print("mismatch:", problem)
print("panel vocabulary OK" if not problems else "%d mismatches" % len(problems))
sys.exit(1 if problems else 0)
