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


def elf_section_names(data: bytes) -> set:
    """Section names of a 64-bit little-endian ELF file (ELF-64 Object File
    Format 1.5: e_shoff at 0x28, e_shnum at 0x3C, e_shstrndx at 0x3E; a
    64-byte section header with sh_name at 0, sh_offset at 0x18, sh_size
    at 0x20)."""
    import struct

    assert data[:4] == b"\x7fELF" and data[4] == 2 and data[5] == 1, "not an ELF64 LE file"
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum, shstrndx = struct.unpack_from("<HHH", data, 0x3A)
    headers = [struct.unpack_from("<I20xQQ", data, shoff + k * shentsize) for k in range(shnum)]
    _, str_offset, str_size = headers[shstrndx]
    names = data[str_offset : str_offset + str_size]
    return {names[n : names.index(b"\0", n)].decode() for n, _, _ in headers}


def test_shipped_library_is_stripped_and_small(fmu_path):
    """The FMU ships the `fmu` profile's library (Cargo.toml: fat LTO, one
    codegen unit, no debug info, stripped): no debug or symbol-table
    sections, the 34 exports kept in the dynamic symbol table, and the
    size bounds (library < 4 MB, .fmu < 2 MB; 12.5 MB and about 3.4 MB
    with the release profile's debug info)."""
    import os

    with zipfile.ZipFile(fmu_path) as z:
        so = z.read("binaries/linux64/gearpair.so")
    sections = elf_section_names(so)
    assert ".dynsym" in sections
    assert ".symtab" not in sections, "symbols not stripped"
    debug = sorted(s for s in sections if s.startswith(".debug"))
    assert not debug, f"debug sections shipped: {debug}"
    for name in (b"fmi2Instantiate", b"fmi2DoStep", b"fmi2GetStringStatus"):
        assert name + b"\0" in so, name
    assert len(so) < 4_000_000, f"gearpair.so is {len(so)} bytes"
    assert os.path.getsize(fmu_path) < 2_000_000, f"gearpair.fmu is {os.path.getsize(fmu_path)} bytes"
