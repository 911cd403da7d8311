import sys

from graybox.cli import main

sys.exit(main())
