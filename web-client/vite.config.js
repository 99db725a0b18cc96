// The page is built into dist/, which the mtlhrl binary embeds and serves at `/`; `base: './'`
// keeps its asset links relative, so the page works under any prefix and offline.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
  },
});
