"""Shared by pe_checks.py and packed_checks.py: the hybrid-GPU exports NVIDIA's and AMD's
drivers read (NvOptimusEnablement, AmdPowerXpressRequestHighPerformance), both DWORD 1."""

GPU_EXPORTS = ("NvOptimusEnablement", "AmdPowerXpressRequestHighPerformance")


def gpu_exports(pe):
    """name -> the DWORD the export points at, for the exports of GPU_EXPORTS found."""
    found = {}
    for symbol in getattr(getattr(pe, "DIRECTORY_ENTRY_EXPORT", None), "symbols", []):
        name = symbol.name.decode() if symbol.name else ""
        if name in GPU_EXPORTS:
            found[name] = pe.get_dword_at_rva(symbol.address)
    return found
