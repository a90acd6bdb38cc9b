package spacetow.trace.diff;

import java.util.List;
import java.util.Locale;

/**
 * The error growth as an inline SVG: the largest absolute error of each field group against the
 * update on a log scale, like {@link DiffPlot}'s PNG. At most {@link #POINTS} points per group
 * (each the largest error of its run of updates), so the page stays small for long traces.
 * Updates with no error are left out: a log axis cannot show zero.
 */
final class ErrorSvg {
    static final int POINTS = 500;
    private static final int WIDTH = 800;
    private static final int HEIGHT = 300;
    private static final int LEFT = 60;
    private static final int BOTTOM = 30;
    private static final String[] COLORS = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

    private ErrorSvg() {
    }

    static String render(DiffReport r) {
        long n = r.lastCompared();
        double min = Double.POSITIVE_INFINITY;
        double max = 0.0;
        for (double e : r.errors().allErrors()) {
            if (e > 0.0 && Double.isFinite(e)) {
                min = Math.min(min, e);
                max = Math.max(max, e);
            }
        }
        StringBuilder sb = new StringBuilder();
        sb.append("<svg class=\"error-plot\" xmlns=\"http://www.w3.org/2000/svg\" width=\"").append(WIDTH)
                .append("\" height=\"").append(HEIGHT).append("\" role=\"img\"><title>largest absolute error per field"
                        + " group against the update (log scale)</title>\n");
        if (max == 0.0 || n == 0) {
            sb.append("<text x=\"").append(LEFT).append("\" y=\"40\">no error: every compared value has the same bits"
                    + "</text>\n</svg>\n");
            return sb.toString();
        }
        double lo = StrictMath.floor(StrictMath.log10(min));
        double hi = Math.max(lo + 1, StrictMath.ceil(StrictMath.log10(max)));
        axes(sb, n, lo, hi);
        List<DiffReport.Bucket> runs = r.growth(POINTS);
        for (FieldGroup g : FieldGroup.values()) {
            series(sb, runs, g, n, lo, hi, COLORS[g.ordinal()]);
            sb.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"%d\" fill=\"%s\">%s</text>%n",
                    LEFT + 10 + 130 * g.ordinal(), 15, COLORS[g.ordinal()], g.key()));
        }
        return sb.append("</svg>\n").toString();
    }

    private static void axes(StringBuilder sb, long n, double lo, double hi) {
        int bottom = HEIGHT - BOTTOM;
        sb.append(String.format(Locale.ROOT, "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"#888\"/>%n", LEFT,
                bottom, WIDTH - 10, bottom));
        sb.append(String.format(Locale.ROOT, "<line x1=\"%d\" y1=\"20\" x2=\"%d\" y2=\"%d\" stroke=\"#888\"/>%n", LEFT,
                LEFT, bottom));
        sb.append(String.format(Locale.ROOT, "<text x=\"%d\" y=\"%d\">update 1</text><text x=\"%d\" y=\"%d\""
                + " text-anchor=\"end\">update %d</text>%n", LEFT, HEIGHT - 8, WIDTH - 10, HEIGHT - 8, n));
        sb.append(String.format(Locale.ROOT, "<text x=\"4\" y=\"%d\">1e%d</text><text x=\"4\" y=\"28\">1e%d</text>%n",
                bottom, (int) lo, (int) hi));
    }

    private static void series(StringBuilder sb, List<DiffReport.Bucket> runs, FieldGroup group, long n, double lo,
            double hi, String color) {
        StringBuilder points = new StringBuilder();
        for (DiffReport.Bucket run : runs) {
            double m = run.maxErrors()[group.ordinal()];
            if (m > 0.0 && Double.isFinite(m)) {
                double x = LEFT + (WIDTH - 10 - LEFT) * (double) (run.from() - 1) / Math.max(1, n - 1);
                double y = (HEIGHT - BOTTOM) - (HEIGHT - BOTTOM - 20) * (StrictMath.log10(m) - lo) / (hi - lo);
                points.append(String.format(Locale.ROOT, "%.1f,%.1f ", x, y));
            }
        }
        if (points.length() > 0) {
            sb.append("<polyline fill=\"none\" stroke=\"").append(color).append("\" points=\"").append(points.toString().trim())
                    .append("\"/>\n");
        }
    }
}
