"""The top-level package: lazy names are listed by dir() and load on first use."""

import subprocess
import sys


def test_dir_lists_the_lazy_names_without_importing_them():
    # issue 16: dir(vtcs) did not show load_vehicle, cosim, ... (PEP 562 __dir__ missing)
    code = ("import sys, vtcs; d = dir(vtcs); "
            "assert {'load_vehicle', 'Vehicle', 'ParameterSet', 'cosim', 'stability', '__version__'} <= set(d), d; "
            "assert 'vtcs.cosim' not in sys.modules and 'pyvista' not in sys.modules; "
            "assert callable(vtcs.load_vehicle)")
    subprocess.run([sys.executable, "-c", code], check=True)
