// Shared checks of the derived Foxglove channels (docs/console.md, "Derived channels") for
// the Node tests: what each channel must be, and validators built from @foxglove/schemas.
import Ajv from "ajv";
import * as foxglove from "@foxglove/schemas/jsonschema.js";

export const kDerived = [
  { topic: "/despin/tf", schemaName: "foxglove.FrameTransform", type: "FrameTransform" },
  { topic: "/despin/scene/target", schemaName: "foxglove.SceneUpdate", type: "SceneUpdate" },
  { topic: "/despin/scene/pulse", schemaName: "foxglove.SceneUpdate", type: "SceneUpdate" },
  { topic: "/despin/log", schemaName: "foxglove.Log", type: "Log" },
];

const ajv = new Ajv({ allErrors: true, strict: false });
const validators = new Map(kDerived.map((d) => [d.type, ajv.compile(foxglove[d.type])]));

// Throws unless the channel's encodings and schema are exactly @foxglove/schemas' (the
// schema text parsed: key order is JSON's business, not Foxglove's).
export function checkDerivedChannel(d, encoding, schemaName, schemaEncoding, schemaText) {
  if (encoding !== "json") throw new Error(`${d.topic}: encoding ${encoding}, expected json`);
  if (schemaName !== d.schemaName) throw new Error(`${d.topic}: schemaName ${schemaName}, expected ${d.schemaName}`);
  if (schemaEncoding !== "jsonschema") throw new Error(`${d.topic}: schemaEncoding ${schemaEncoding}, expected jsonschema`);
  if (JSON.stringify(JSON.parse(schemaText)) !== JSON.stringify(foxglove[d.type]))
    throw new Error(`${d.topic}: schema is not @foxglove/schemas' ${d.schemaName}`);
}

// Parses and validates one message; returns the object.
export function decodeDerived(d, bytes) {
  const value = JSON.parse(new TextDecoder().decode(bytes));
  const validate = validators.get(d.type);
  if (!validate(value)) throw new Error(`${d.topic}: ${ajv.errorsText(validate.errors)}`);
  return value;
}

export const seconds = (t) => t.sec + t.nsec * 1e-9;
