"""Put the package python/dilatant_tools on the path of the scripts here:
'import dilatant_path' before importing from it."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
