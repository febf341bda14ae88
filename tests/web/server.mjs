// A static file server for the built site, on 127.0.0.1 and a free port the system picks:
// the page loads its .wasm with WebAssembly.instantiateStreaming, which needs the
// application/wasm type (file:// URLs cannot fetch at all).
import fs from "node:fs";
import http from "node:http";
import path from "node:path";

const TYPES = {
  ".toml": "application/toml; charset=utf-8",
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".data": "application/octet-stream",
  ".json": "application/json",
  ".png": "image/png",
  ".css": "text/css; charset=utf-8",
  ".ico": "image/x-icon",
};

// Serves `root`, and each folder of `mounts` ({"/prefix/": folder}) under its prefix, as
// files a teacher puts beside the page; resolves to {url, close()} once listening. Every
// request gets the file's whole body (no caching headers: each test page loads afresh, as a
// first visit would).
export async function startServer(root, mounts = {}) {
  const server = http.createServer((request, response) => {
    let urlPath = decodeURIComponent(new URL(request.url, "http://x").pathname);
    let base = path.resolve(root);
    for (const [prefix, folder] of Object.entries(mounts)) {
      if (urlPath.startsWith(prefix)) {
        base = path.resolve(folder);
        urlPath = "/" + urlPath.slice(prefix.length);
      }
    }
    const file = path.join(base, urlPath.endsWith("/") ? urlPath + "index.html" : urlPath);
    if (!file.startsWith(base + path.sep)) {  // no "../" out of the site
      response.writeHead(403).end();
      return;
    }
    fs.readFile(file, (error, body) => {
      if (error) {
        response.writeHead(404, {"Content-Type": "text/plain"}).end("not found\n");
        return;
      }
      const type = TYPES[path.extname(file).toLowerCase()] ?? "application/octet-stream";
      response.writeHead(200, {"Content-Type": type, "Content-Length": body.length,
                               "Cache-Control": "no-store"});
      response.end(request.method === "HEAD" ? undefined : body);
    });
  });
  await new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(0, "127.0.0.1", resolve);
  });
  const {port} = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => new Promise((resolve) => {
      server.closeAllConnections();
      server.close(() => resolve());
    }),
  };
}
