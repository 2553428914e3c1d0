import sys

from mmps.cli import main

sys.exit(main())
