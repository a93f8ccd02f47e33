"""The archive gearpair.fmu follows the FMI 2.0.4 packaging rules
(sec. 2.3; checklist sec. 6): exactly the three entries, deflate, "version
needed to extract" <= 2.0 (no zip64), forward slashes, no absolute or ./
names, the library named after the modelIdentifier."""

import zipfile

EXPECTED = {"modelDescription.xml", "binaries/linux64/gearpair.so", "documentation/index.html"}


def test_archive_layout_and_compression(fmu_path, model_description):
    with zipfile.ZipFile(fmu_path) as z:
        infos = z.infolist()
        names = {i.filename for i in infos}
        assert names == EXPECTED
        for i in infos:
            assert i.compress_type == zipfile.ZIP_DEFLATED, i.filename
            assert i.extract_version <= 20, (i.filename, i.extract_version)
            assert "\\" not in i.filename and not i.filename.startswith(("/", "./"))
            assert i.filename.isascii()
        assert z.testzip() is None
        xml = z.read("modelDescription.xml").decode()
    assert model_description.coSimulation.modelIdentifier == "gearpair"
    assert f'guid="{model_description.guid}"' in xml
