"""One JUnit result file for a check script, as `scripts/test_summary.py` reads them."""
import os
import xml.etree.ElementTree as ET


def write(results_dir, suite, cases):
    """Writes RESULTS_DIR/SUITE.xml: `cases` is [(name, failure message or None)]."""
    os.makedirs(results_dir, exist_ok=True)
    root = ET.Element("testsuite", name=suite, tests=str(len(cases)),
                      failures=str(sum(1 for _, why in cases if why)))
    for name, why in cases:
        case = ET.SubElement(root, "testcase", classname=suite, name=name)
        if why:
            ET.SubElement(case, "failure", message=why)
    ET.ElementTree(root).write(os.path.join(results_dir, suite + ".xml"), encoding="utf-8", xml_declaration=True)
