package spacetow.trace.diff;

/**
 * A self-contained HTML page around report fragments: inline style and one small inline script
 * (hiding or showing the events both runs share), nothing fetched from anywhere.
 */
public final class HtmlPage {
    private static final String STYLE = """
            body{font-family:system-ui,sans-serif;margin:2em;color:#222}
            table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}
            th{background:#f3f3f3}.differ,.DIVERGED,.MISSING,.BROKEN,.NEW{color:#b00}.same,.OK{color:#070}
            tr.onlyExpected td,tr.onlyActual td{background:#fee}tr.shifted td{background:#ffd}
            body.hide-identical tr.identical{display:none}svg{border:1px solid #ccc;background:#fff}
            """;
    private static final String SCRIPT = """
            document.getElementById('toggle-identical').addEventListener('change', function (e) {
              document.body.classList.toggle('hide-identical', e.target.checked);
            });
            """;

    private HtmlPage() {
    }

    /** A whole page titled {@code title} holding {@code body} (already HTML). */
    public static String render(String title, String body) {
        return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title)
                + "</title>\n<style>\n" + STYLE + "</style>\n</head>\n<body>\n<h1>" + escape(title) + "</h1>\n"
                + "<label><input type=\"checkbox\" id=\"toggle-identical\"> hide events both runs share</label>\n"
                + body + "<script>\n" + SCRIPT + "</script>\n</body>\n</html>\n";
    }

    /** Text as HTML: the five characters that mean something there escaped. */
    public static String escape(String text) {
        StringBuilder sb = new StringBuilder(text.length());
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            switch (c) {
                case '&' -> sb.append("&amp;");
                case '<' -> sb.append("&lt;");
                case '>' -> sb.append("&gt;");
                case '"' -> sb.append("&quot;");
                case '\'' -> sb.append("&#39;");
                default -> sb.append(c);
            }
        }
        return sb.toString();
    }
}
