package spacetow.bench;

import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.world.Preset;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Polygon;
import java.awt.Shape;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.io.OutputStream;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberTickUnit;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * One scene's Pareto plot: error against cost, both logarithmic, one colour per integrator, squares
 * for next-iteration impulses and triangles for same-iteration ones, the frontier as a line and the
 * presets marked. Unstable points are left out. An error of exactly 0
 * (free fall is exact for the higher-order integrators) is drawn at {@link #ERROR_FLOOR}.
 */
final class ParetoPlot {
    static final double ERROR_FLOOR = 1e-16;
    static final int WIDTH = 900;
    static final int HEIGHT = 560;
    private static final Shape SQUARE = new Rectangle2D.Double(-3, -3, 6, 6);
    private static final Shape TRIANGLE = new Polygon(new int[] {0, 4, -4}, new int[] {-4, 4, 4}, 3);

    private ParetoPlot() {
    }

    static void write(String scene, List<StudyPoint> points, OutputStream out) throws IOException {
        System.setProperty("java.awt.headless", "true");
        XYSeriesCollection data = new XYSeriesCollection();
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer();
        Color[] colours = {new Color(0x1f77b4), new Color(0xff7f0e), new Color(0x2ca02c)};
        for (Integrator integrator : Integrator.values()) {
            for (ImpulseTiming timing : ImpulseTiming.values()) {
                XYSeries series = pointSeries(points, integrator, timing);
                if (series.isEmpty()) {
                    // levels have no same-iteration points; an empty series would only clutter the legend
                    continue;
                }
                int i = data.getSeriesCount();
                data.addSeries(series);
                renderer.setSeriesLinesVisible(i, false);
                renderer.setSeriesPaint(i, colours[integrator.ordinal()]);
                renderer.setSeriesShape(i, timing == ImpulseTiming.NEXT_ITERATION ? SQUARE : TRIANGLE);
            }
        }
        XYSeries soft = softSeries(points);
        if (!soft.isEmpty()) {
            int i = data.getSeriesCount();
            data.addSeries(soft);
            renderer.setSeriesLinesVisible(i, false);
            renderer.setSeriesPaint(i, new Color(0x9467bd));
            renderer.setSeriesShape(i, SQUARE);
        }
        XYSeries frontier = new XYSeries("frontier", true, true);
        for (StudyPoint p : StudyReport.frontierOf(points)) {
            frontier.add(p.nsPerSimSecond() / 1e3, Math.max(ERROR_FLOOR, p.outcome().error()));
        }
        data.addSeries(frontier);
        XYSeries presets = new XYSeries("presets", false, true);
        for (Preset preset : Preset.values()) {
            StudyPoint p = StudyReport.presetPoint(points, preset);
            if (p != null && p.outcome().stable() && Double.isFinite(p.outcome().error())) {
                presets.add(p.nsPerSimSecond() / 1e3, Math.max(ERROR_FLOOR, p.outcome().error()));
            }
        }
        data.addSeries(presets);
        String kind = points.get(0).errorKind();
        LogAxis x = new LogAxis("cost: CPU µs per simulated second");
        LogAxis y = new LogAxis("error (" + kind + ")");
        x.setSmallestValue(1e-3);
        y.setSmallestValue(ERROR_FLOOR);
        // one tick per power of ten on both axes
        x.setTickUnit(new NumberTickUnit(1.0));
        y.setTickUnit(new NumberTickUnit(1.0));
        int f = data.getSeriesCount() - 2;
        renderer.setSeriesShapesVisible(f, false);
        renderer.setSeriesPaint(f, Color.BLACK);
        renderer.setSeriesStroke(f, new BasicStroke(1.5f));
        renderer.setSeriesLinesVisible(f + 1, false);
        renderer.setSeriesPaint(f + 1, Color.RED);
        renderer.setSeriesShape(f + 1, new java.awt.geom.Ellipse2D.Double(-6, -6, 12, 12));
        XYPlot plot = new XYPlot(data, x, y, renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart(scene + ": error against cost (" + points.size() + " settings)",
                JFreeChart.DEFAULT_TITLE_FONT, plot, true);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.writeChartAsPNG(out, chart, WIDTH, HEIGHT);
    }

    /** The stable points of one integrator and impulse timing, named e.g. {@code rk4 next}. */
    private static XYSeries pointSeries(List<StudyPoint> points, Integrator integrator, ImpulseTiming timing) {
        String name = new Setting(integrator, 1, 1).integratorLabel() + " " + Setting.timingLabel(timing);
        XYSeries series = new XYSeries(name, false, true);
        for (StudyPoint p : points) {
            Setting s = p.setting();
            if (!s.contacts().soft() && s.integrator() == integrator && s.contacts().timing() == timing) {
                addPoint(series, p);
            }
        }
        return series;
    }

    /** The stable soft-step points, named {@code soft}. */
    private static XYSeries softSeries(List<StudyPoint> points) {
        XYSeries series = new XYSeries("soft", false, true);
        for (StudyPoint p : points) {
            if (p.setting().contacts().soft()) {
                addPoint(series, p);
            }
        }
        return series;
    }

    private static void addPoint(XYSeries series, StudyPoint p) {
        if (p.outcome().stable() && Double.isFinite(p.outcome().error())) {
            series.add(p.nsPerSimSecond() / 1e3, Math.max(ERROR_FLOOR, p.outcome().error()));
        }
    }
}
