package spacetow.trace.diff;

import java.awt.Color;
import java.io.IOException;
import java.io.OutputStream;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The error growth as a PNG: the largest absolute error of each field group against the update,
 * on a logarithmic axis (errors of one ulp and of metres belong on one chart), one point per
 * point of the report's bounded curve ({@link ErrorCurve}: every update of a diff of up to
 * {@value ErrorSeries#CAP} updates). Updates with no error are left out, as a log axis cannot show zero. Written to a stream: the command puts the
 * file in place (spacetow.files.OutputFile), so the target is never half written.
 */
public final class DiffPlot {
    static final int WIDTH = 1000;
    static final int HEIGHT = 560;

    private DiffPlot() {
    }

    public static void write(DiffReport r, OutputStream out) throws IOException {
        System.setProperty("java.awt.headless", "true");
        XYSeriesCollection data = new XYSeriesCollection();
        for (FieldGroup group : FieldGroup.values()) {
            XYSeries series = new XYSeries(group.key(), false, false);
            r.errors().forEachPoint(group, (update, e) -> {
                if (e > 0.0 && Double.isFinite(e)) {
                    series.add(update, e);
                }
            });
            data.addSeries(series);
        }
        String mode = r.tolerance().isExact() ? "exact" : "tolerance";
        JFreeChart chart = ChartFactory.createXYLineChart("Error growth: " + r.actualName() + " against "
                + r.expectedName() + " (" + mode + ")", "update", "largest absolute error", data,
                PlotOrientation.VERTICAL, true, false, false);
        XYPlot plot = chart.getXYPlot();
        Color[] colors = {new Color(0xd62728), new Color(0x1f77b4), new Color(0x2ca02c), new Color(0x9467bd)};
        for (int i = 0; i < colors.length; i++) {
            plot.getRenderer().setSeriesPaint(i, colors[i]);
        }
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        LogAxis axis = new LogAxis("largest absolute error (log scale)");
        axis.setSmallestValue(1e-300);
        plot.setRangeAxis(axis);
        if (r.lastCompared() > 0) {
            plot.getDomainAxis().setRange(0.0, Math.max(1.0, r.lastCompared()));
        }
        ChartUtils.writeChartAsPNG(out, chart, WIDTH, HEIGHT);
    }
}
