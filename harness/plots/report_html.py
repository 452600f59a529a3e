#!/usr/bin/python3
"""report.md -> self-contained report.html: report_html.py REPORT.md OUT.html TITLE.

Run by harness::writeReport (harness/Report.cpp) after report.md is written; OUT.html is the
temporary name of the atomic write. The Markdown is converted by Python-Markdown (Debian
python3-markdown) with its `tables` and `fenced_code` extensions, then the element tree is adjusted
so that the page needs nothing outside itself and reads like the report:
- an image with a relative path is embedded as a data: URI (base64 of the file next to
  REPORT.md); a missing file becomes the note "[image FILE missing]";
- a link keeps its text and shows its target in <code> after it, without an href (the page neither
  loads nor links anything else);
- a paragraph holding only an image becomes a <figure> with the image's alt text as <figcaption>;
  the caption paragraph report.md repeats under the image is dropped;
- table cells reading PASS or FAIL get class "pass" or "fail" (coloured by the inline CSS).
The report's Markdown is generated, not written by hand, so two Python-Markdown rules are narrowed
to what it means: emphasis is **bold** only (a single * stays literal: reference formulas such as
"m*^2/(R* E*^2 v)" carry asterisks), and raw HTML is shown as text, never interpreted (case names
and messages may contain < and >).
Exit status 3 means Python-Markdown is missing.
"""
import base64
import html
import mimetypes
import os
import sys
import xml.etree.ElementTree as etree

try:
    import markdown
    from markdown.extensions import Extension
    from markdown.inlinepatterns import SimpleTagInlineProcessor
    from markdown.treeprocessors import Treeprocessor
except ImportError as error:  # reported by the harness as "markdown is not available"
    print(f"cannot import markdown: {error}", file=sys.stderr)
    sys.exit(3)

CSS = """body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;color:#1d2733;line-height:1.45}
h1{border-bottom:2px solid #3b6ea5;padding-bottom:.3rem}h2{border-bottom:1px solid #c8d3df;padding-bottom:.2rem;margin-top:2rem}
table{border-collapse:collapse;margin:1rem 0;font-size:.9rem}th,td{border:1px solid #c8d3df;padding:.25rem .5rem;text-align:left;vertical-align:top}
th{background:#eef3f8}tr:nth-child(even) td{background:#f8fafc}code{background:#f1f3f5;padding:0 .2rem;border-radius:3px}
pre{background:#f1f3f5;padding:.6rem;overflow-x:auto}img{max-width:100%;border:1px solid #e1e6eb}
td.pass{color:#17692e;font-weight:600}td.fail{color:#b3261e;font-weight:600}figure{margin:1rem 0}figcaption{font-size:.9rem;color:#4a5866}"""


def text_of(element):
    return "".join(element.itertext()).strip()


class SelfContained(Treeprocessor):
    def __init__(self, md, image_dir):
        super().__init__(md)
        self.image_dir = image_dir

    def run(self, root):
        self.figures(root)
        parents = {child: parent for parent in root.iter() for child in parent}
        for img in list(root.iter("img")):
            self.embed(img, parents[img])
        for a in list(root.iter("a")):
            self.unlink(a)
        for td in root.iter("td"):
            if text_of(td) in ("PASS", "FAIL") and len(td) == 0:
                td.set("class", text_of(td).lower())

    def figures(self, root):
        children = list(root)
        for k, p in enumerate(children):
            if p.tag != "p" or len(p) != 1 or p[0].tag != "img" or (p.text or "").strip() or (p[0].tail or "").strip():
                continue
            alt = p[0].get("alt", "")
            p.tag = "figure"
            caption = etree.SubElement(p, "figcaption")
            caption.text = alt
            following = children[k + 1] if k + 1 < len(children) else None
            if following is not None and following.tag == "p" and len(following) == 0 and text_of(following) == alt:
                root.remove(following)

    def embed(self, img, parent):
        source = img.get("src", "")
        path = os.path.join(self.image_dir, source)
        if "://" not in source and not source.startswith("data:") and os.path.isfile(path):
            with open(path, "rb") as f:
                data = base64.b64encode(f.read()).decode("ascii")
            mime = mimetypes.guess_type(path)[0] or "image/png"
            img.set("src", f"data:{mime};base64,{data}")
            return
        note = etree.Element("em")
        note.text = f"[image {source} missing]"
        note.tail = img.tail
        index = list(parent).index(img)
        parent.remove(img)
        parent.insert(index, note)

    def unlink(self, a):
        target = a.attrib.pop("href", "")
        a.attrib.pop("title", None)
        a.tag = "span"
        if len(a):
            a[-1].tail = (a[-1].tail or "") + " ("
        else:
            a.text = (a.text or "") + " ("
        code = etree.SubElement(a, "code")
        code.text = target
        code.tail = ")"


class ReportExtension(Extension):
    def __init__(self, image_dir):
        super().__init__()
        self.image_dir = image_dir

    def extendMarkdown(self, md):
        md.inlinePatterns.deregister("em_strong")
        md.inlinePatterns.deregister("em_strong2")
        md.inlinePatterns.register(SimpleTagInlineProcessor(r"(\*{2})(.+?)\1", "strong"), "strong", 60)
        md.inlinePatterns.deregister("html")
        md.preprocessors.deregister("html_block")
        md.treeprocessors.register(SelfContained(md, self.image_dir), "self_contained", 5)


def main(md_path, html_path, title):
    with open(md_path, encoding="utf-8") as f:
        text = f.read()
    converter = markdown.Markdown(
        extensions=["tables", "fenced_code", ReportExtension(os.path.dirname(os.path.abspath(md_path)))]
    )
    body = converter.convert(text)
    page = (
        '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8"><title>'
        + html.escape(title)
        + "</title>\n<style>"
        + CSS
        + "</style></head><body>\n"
        + body
        + "\n</body></html>\n"
    )
    with open(html_path, "w", encoding="utf-8") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        print("usage: report_html.py REPORT.md OUT.html TITLE", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2], sys.argv[3])
