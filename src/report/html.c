/* html.c — page shell, style sheets and table of contents. */
#include "report/html.h"

static const char style[] =
    ":root{--ink:#1d1d1f;--muted:#5c5c66;--rule:#c9c9cf;--faint:#f4f4f1;"
    "--accent:#1f4e79;--miss:#b3261e;--miss-bg:#fbeaea;}\n"
    "html{font-size:16px;}\n"
    "body{margin:0;color:var(--ink);background:#fff;font-family:'DejaVu Serif',"
    "Georgia,'Times New Roman',serif;line-height:1.55;}\n"
    "main{max-width:54rem;margin:0 auto;padding:2rem 1.5rem 4rem;}\n"
    "h1,h2,h3,h4,nav,figcaption,table,.meta{font-family:'DejaVu Sans',"
    "'Helvetica Neue',Arial,sans-serif;}\n"
    "h1{font-size:1.9rem;line-height:1.25;margin:0 0 .4rem;}\n"
    "h2{font-size:1.4rem;margin:2.6rem 0 .8rem;padding-bottom:.25rem;"
    "border-bottom:1px solid var(--rule);}\n"
    "h3{font-size:1.15rem;margin:2rem 0 .6rem;}\n"
    "h4{font-size:1rem;margin:1.5rem 0 .5rem;}\n"
    ".secno{color:var(--muted);margin-right:.5em;}\n"
    ".meta{color:var(--muted);font-size:.9rem;margin:0 0 1.5rem;}\n"
    "a{color:var(--accent);}\n"
    "code{font-family:'DejaVu Sans Mono',Menlo,Consolas,monospace;font-size:.88em;}\n"
    "pre{background:var(--faint);padding:.75rem 1rem;overflow-x:auto;}\n"
    "nav.toc{background:var(--faint);border:1px solid var(--rule);padding:.8rem 1.2rem;"
    "margin:1.5rem 0 2rem;font-size:.95rem;}\n"
    "nav.toc .toc-title{font-weight:bold;margin:0 0 .4rem;}\n"
    "nav.toc ul{list-style:none;margin:0;padding-left:0;}\n"
    "nav.toc ul ul{padding-left:1.6rem;}\n"
    "nav.toc a{text-decoration:none;}\n"
    "figure{margin:1.8rem 0;}\n"
    "figure.figure img{display:block;max-width:100%;height:auto;margin:0 auto;}\n"
    "figcaption{font-size:.9rem;color:var(--ink);margin:.5rem 0;}\n"
    "figcaption p{margin:0;}\n"
    "figcaption .label{font-weight:bold;}\n"
    ".table-wrap{overflow-x:auto;}\n"
    "table{border-collapse:collapse;font-size:.86rem;margin:.6rem 0 1rem;}\n"
    "th,td{padding:.3rem .55rem;vertical-align:top;text-align:left;}\n"
    "thead th{border-bottom:2px solid var(--ink);vertical-align:bottom;}\n"
    "tbody tr{border-bottom:1px solid var(--rule);}\n"
    "td.num,th.num{text-align:right;font-variant-numeric:tabular-nums;}\n"
    ".unit{color:var(--muted);font-weight:normal;white-space:nowrap;}\n"
    ".na,.na-note{color:var(--muted);}\n"
    ".na-note{font-size:.85em;}\n"
    "table.params tr.section-start{border-top:2px solid var(--rule);}\n"
    "table.params td.section{font-weight:bold;}\n"
    "table.params td.num{white-space:nowrap;}\n"
    "table.params tr.calibrated td.source{font-weight:bold;color:var(--accent);}\n"
    "table.params td.range,table.params td.origin{white-space:nowrap;color:var(--muted);}\n"
    "table.claims tr.miss{background:var(--miss-bg);box-shadow:inset 4px 0 0 var(--miss);}\n"
    "table.claims tr.miss td.agree{color:var(--miss);}\n"
    "table.claims{table-layout:fixed;width:100%;}\n"
    "table.claims th:nth-child(1){width:2.2rem;}\n"
    "table.claims th:nth-child(2){width:30%;}\n"
    "table.claims th:nth-child(3){width:12%;}\n"
    "table.claims th:nth-child(4){width:17%;}\n"
    "table.claims th:nth-child(6){width:4.2rem;}\n"
    "table.claims td.test code{font-size:.8em;overflow-wrap:anywhere;}\n"
    ".claims-summary{font-family:'DejaVu Sans',Arial,sans-serif;font-weight:bold;}\n"
    ".table-note{font-size:.85rem;color:var(--muted);margin-top:-.4rem;}\n"
    ".equations{background:var(--faint);padding:.6rem 1rem;margin:1rem 0;"
    "font-family:'DejaVu Serif',Georgia,serif;}\n"
    ".equations p{margin:.25rem 0;}\n"
    ".placeholder{border:2px dashed var(--miss);padding:.6rem 1rem;color:var(--miss);}\n"
    ".included{border-left:3px solid var(--rule);padding-left:1rem;}\n"
    "table.files code.sha{font-size:.78em;word-break:break-all;}\n"
    "table.kv th{white-space:nowrap;padding-right:1.2rem;}\n";

static const char print_style[] =
    "@media print{\n"
    "@page{size:A4;margin:18mm 16mm 20mm;}\n"
    "html{font-size:10pt;}\n"
    "main{max-width:none;padding:0;}\n"
    "nav.toc{display:none;}\n"
    "a{color:inherit;text-decoration:none;}\n"
    "h2,h3,h4{break-after:avoid;page-break-after:avoid;}\n"
    "figure{break-inside:avoid;page-break-inside:avoid;}\n"
    "figure.table{break-inside:auto;page-break-inside:auto;}\n"
    "figure.table figcaption{break-after:avoid;page-break-after:avoid;}\n"
    "thead{display:table-header-group;}\n"
    "tr,img{break-inside:avoid;page-break-inside:avoid;}\n"
    ".table-wrap{overflow:visible;}\n"
    "table{font-size:8pt;}\n"
    "table.claims tr.miss{-webkit-print-color-adjust:exact;print-color-adjust:exact;}\n"
    "}\n";

static const char image_check[] =
    "<script>\n"
    "(function(){\n"
    "  function check(){\n"
    "    var imgs=document.images,bad=0;\n"
    "    for(var i=0;i<imgs.length;i++)\n"
    "      if(!(imgs[i].complete&&imgs[i].naturalWidth>0))bad++;\n"
    "    document.body.dataset.imagesOk=bad?'no: '+bad+' of '+imgs.length+' failed'"
    ":'yes: '+imgs.length;\n"
    "  }\n"
    "  if(document.readyState==='complete')check();\n"
    "  else window.addEventListener('load',check);\n"
    "})();\n"
    "</script>\n";

void report_html_toc(struct report_buf *out, const struct report_toc_entry *t, int n)
{
    report_buf_add(out, "<nav class=\"toc\" aria-label=\"Contents\">\n"
                        "<p class=\"toc-title\">Contents</p>\n<ul>\n");
    int open_sub = 0;
    for (int i = 0; i < n; i++) {
        if (t[i].level == 3 && !open_sub) {
            report_buf_add(out, "<ul>\n");
            open_sub = 1;
        } else if (t[i].level == 2 && open_sub) {
            report_buf_add(out, "</li>\n</ul></li>\n");
            open_sub = 0;
        } else if (i > 0) {
            report_buf_add(out, "</li>\n");
        }
        report_buf_printf(out, "<li><a href=\"#%s\"><span class=\"secno\">%s</span>%s</a>",
                          t[i].id, t[i].number, t[i].html);
    }
    if (n > 0)
        report_buf_add(out, open_sub ? "</li>\n</ul></li>\n" : "</li>\n");
    report_buf_add(out, "</ul>\n</nav>\n");
}

void report_html_page(struct report_buf *out, const char *title, const char *body)
{
    report_buf_add(out, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                        "<meta name=\"generator\" content=\"prv report\">\n<title>");
    report_buf_html(out, title);
    report_buf_add(out, "</title>\n<style>\n");
    report_buf_add(out, style);
    report_buf_add(out, print_style);
    report_buf_add(out, "</style>\n</head>\n<body>\n<main>\n");
    report_buf_add(out, body);
    report_buf_add(out, "</main>\n");
    report_buf_add(out, image_check);
    report_buf_add(out, "</body>\n</html>\n");
}
