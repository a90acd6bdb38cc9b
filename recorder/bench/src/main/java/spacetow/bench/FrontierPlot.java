package spacetow.bench;

import java.awt.Color;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Rectangle2D;
import java.io.IOException;
import java.io.OutputStream;
import java.util.List;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.annotations.XYTextAnnotation;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * One bench scene's plot for {@link SceneFrontier}: quality against cost (CPU µs per update), both
 * logarithmic, our settings as blue squares and the reference engine's points as red circles, each
 * labelled. A point below and to the left of another dominates it.
 */
final class FrontierPlot {
    private FrontierPlot() {
    }

    static void write(String scene, List<SceneFrontier.Point> ours, List<ReferencePoint> reference, OutputStream out)
            throws IOException {
        System.setProperty("java.awt.headless", "true");
        XYSeries crappy = new XYSeries("CRAPPY", false, true);
        XYSeries others = new XYSeries("Box2D v3", false, true);
        XYPlot plot = new XYPlot();
        String quality = SceneBenchmark.scene(scene).qualityName();
        for (SceneFrontier.Point p : ours) {
            if (p.result().scene().equals(scene)) {
                crappy.add(p.result().microsPerUpdate(), p.result().quality());
                plot.addAnnotation(label(p.label(), p.result().microsPerUpdate(), p.result().quality()));
            }
        }
        for (ReferencePoint r : reference) {
            if (r.scene().equals(scene)) {
                others.add(r.microsPerUpdate(), r.quality());
                plot.addAnnotation(label(r.label(), r.microsPerUpdate(), r.quality()));
            }
        }
        XYSeriesCollection data = new XYSeriesCollection();
        data.addSeries(crappy);
        data.addSeries(others);
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(false, true);
        renderer.setSeriesPaint(0, new Color(0x1f77b4));
        renderer.setSeriesShape(0, new Rectangle2D.Double(-4, -4, 8, 8));
        renderer.setSeriesPaint(1, new Color(0xd62728));
        renderer.setSeriesShape(1, new Ellipse2D.Double(-5, -5, 10, 10));
        LogAxis x = new LogAxis("cost: CPU µs per update");
        LogAxis y = new LogAxis(quality + " (m)");
        x.setSmallestValue(1e-3);
        y.setSmallestValue(1e-6);
        plot.setDataset(data);
        plot.setDomainAxis(x);
        plot.setRangeAxis(y);
        plot.setRenderer(renderer);
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(Color.LIGHT_GRAY);
        plot.setRangeGridlinePaint(Color.LIGHT_GRAY);
        JFreeChart chart = new JFreeChart(scene + ": " + quality + " against cost", JFreeChart.DEFAULT_TITLE_FONT, plot,
                true);
        chart.setBackgroundPaint(Color.WHITE);
        ChartUtils.writeChartAsPNG(out, chart, ParetoPlot.WIDTH, ParetoPlot.HEIGHT);
    }

    private static XYTextAnnotation label(String text, double x, double y) {
        XYTextAnnotation a = new XYTextAnnotation("  " + text, x, y);
        a.setTextAnchor(TextAnchor.CENTER_LEFT);
        return a;
    }
}
