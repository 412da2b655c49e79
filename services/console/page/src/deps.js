// The page's npm libraries, bundled into vendor/despin-deps.js by `npm run build`
// (deploy/install-deps.sh): the browser cannot load their CommonJS builds directly.
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { FoxgloveClient } from "@foxglove/ws-protocol";

window.despinDeps = { parseIDL, MessageReader, FoxgloveClient };
