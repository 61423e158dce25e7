// A Vite plugin: KaTeX's stylesheet names each font three times (woff2, woff, ttf); every
// browser the page supports reads woff2, so the others are dropped and never bundled (the
// offline file would otherwise carry each font three times as data URLs).
export function katexWoff2() {
  return {
    name: 'katex-woff2',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex[^/]*\.css(\?|$)/.test(id)) return null;
      return code.replace(/,\s*url\([^)]*\.woff\)\s*format\("woff"\)\s*,\s*url\([^)]*\.ttf\)\s*format\("truetype"\)/g, '');
    },
  };
}
