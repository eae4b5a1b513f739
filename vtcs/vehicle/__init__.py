"""Vehicle models: rigid bodies, force elements, topology files, linearisation."""

from .bodies import DOF_NAMES, Body
from .library import load_vehicle, shipped_vehicles, vehicle_files, vehicle_folder
from .model import LinearSystem, Vehicle

__all__ = ["DOF_NAMES", "Body", "LinearSystem", "Vehicle", "load_vehicle", "shipped_vehicles", "vehicle_files",
           "vehicle_folder"]
