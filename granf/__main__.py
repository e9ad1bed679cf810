from granf.cli import main

raise SystemExit(main())
