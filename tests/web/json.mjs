// The first difference between two parsed JSON values, as "path: a against b", or null when
// they are equal; numbers count as equal within `tolerance` (a state's angles pass through
// text and back: a link must give the same numbers, not merely close ones).
export function jsonDifference(a, b, tolerance = 1e-9, at = "state") {
  if (typeof a === "number" && typeof b === "number") {
    return Math.abs(a - b) <= tolerance ? null : `${at}: ${a} against ${b}`;
  }
  if (a === null || b === null || typeof a !== "object" || typeof b !== "object" ||
      Array.isArray(a) !== Array.isArray(b)) {
    return a === b ? null : `${at}: ${JSON.stringify(a)} against ${JSON.stringify(b)}`;
  }
  for (const key of new Set([...Object.keys(a), ...Object.keys(b)])) {
    const where = Array.isArray(a) ? `${at}[${key}]` : `${at}.${key}`;
    if (!(key in a) || !(key in b)) return `${where}: only in the ${key in a ? "first" : "second"}`;
    const difference = jsonDifference(a[key], b[key], tolerance, where);
    if (difference) return difference;
  }
  return null;
}
