package spacetow.bench.extremes;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.Integrator;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;

/**
 * The full stability study behind {@code spacetow bench extremes} and docs/stability.md: every
 * extreme at its full size, one {@link Row} per case, each with its stated bound and whether it
 * holds there. Rows are produced in a fixed order and every scene is seeded, so two runs print the
 * same figures (the only wall-clock figure is the long runs' µs per update).
 */
public final class ExtremesReport {
    /** The extremes, by the name {@code --only} takes, in report order. */
    public static final List<String> EXTREMES = List.of("mass", "impact", "speed", "size", "far", "stiff", "long",
            "deltat", "degenerate", "nonfinite");

    /** One measured case: what was set, what was measured, the figure, the bound and whether it holds. */
    public record Row(String extreme, String setting, String measured, String figure, String bound, boolean holds) {
    }

    /**
     * Sizes of the study.
     *
     * @param longUpdates updates of each long run (10⁶ for the published figures)
     * @param shots shots per speed case (200 for the published figures)
     */
    public record Scale(long longUpdates, int shots) {
        public static final Scale FULL = new Scale(1_000_000, 200);

        public Scale {
            if (longUpdates < 1) {
                throw new IllegalArgumentException("long-run updates must be >= 1 but was " + longUpdates);
            }
            if (shots < 1) {
                throw new IllegalArgumentException("shots must be >= 1 but was " + shots);
            }
        }
    }

    private final Scale scale;
    private final Consumer<Row> sink;

    private ExtremesReport(Scale scale, Consumer<Row> sink) {
        this.scale = scale;
        this.sink = sink;
    }

    /** Runs the named extremes (a subset of {@link #EXTREMES}) in report order, passing each row to {@code sink} as it is measured. */
    public static void run(List<String> extremes, Scale scale, Consumer<Row> sink) {
        for (String e : extremes) {
            if (!EXTREMES.contains(e)) {
                throw new IllegalArgumentException("extreme must be one of " + EXTREMES + " but was '" + e + "'");
            }
        }
        ExtremesReport report = new ExtremesReport(scale, sink);
        for (String e : EXTREMES) {
            if (extremes.contains(e)) {
                report.runOne(e);
            }
        }
    }

    private void runOne(String extreme) {
        switch (extreme) {
            case "mass" -> mass();
            case "impact" -> impact();
            case "speed" -> speed();
            case "size" -> size();
            case "far" -> far();
            case "stiff" -> stiff();
            case "long" -> longRuns();
            case "deltat" -> deltaT();
            case "degenerate" -> cases("degenerate", BadInput.degenerate(), "refused with a message");
            default -> {
                cases("nonfinite", BadInput.nonFiniteInput(), "refused at the API");
                cases("nonfinite", BadInput.nonFiniteInside(), "caught at the end of the update");
            }
        }
    }

    private void row(String extreme, String setting, String measured, String figure, String bound, boolean holds) {
        sink.accept(new Row(extreme, setting, measured, figure, bound, holds));
    }

    private void mass() {
        double[][] cases = {{1e3, 100}, {1e4, 100}, {1e4, 400}, {1e6, 100}, {1e6, 1000}, {1e6, 4000}, {1e6, 8000}};
        for (double[] c : cases) {
            MassRatio.StackResult r = MassRatio.stack(c[0], (int) c[1], 250);
            boolean holds = r.topOverlap() <= 0.01 && r.bottomOverlap() <= 0.01 && r.slide() <= 0.01;
            row("mass", String.format(Locale.ROOT, "heavy box on light 1:%s, %d iterations", sci(c[0]), (int) c[1]),
                    "max overlap top/bottom, slide (5 s)",
                    sci(r.topOverlap()) + " / " + sci(r.bottomOverlap()) + ", " + sci(r.slide()), "each <= 0.01", holds);
        }
        // per preset, 10 s: where heavy-on-light stops holding (docs/stability.md, mass ratios)
        for (Preset preset : Preset.values()) {
            for (double ratio : new double[] {1e3, 1e4, 1e5, 1e6}) {
                MassRatio.StackResult r = MassRatio.stack(preset.config(), ratio, 500);
                boolean holds = r.topOverlap() <= 0.01 && r.bottomOverlap() <= 0.01 && r.slide() <= 0.01;
                row("mass", String.format(Locale.ROOT, "heavy box on light 1:%s, preset %s", sci(ratio), preset.label()),
                        "max overlap top/bottom, slide (10 s)",
                        sci(r.topOverlap()) + " / " + sci(r.bottomOverlap()) + ", " + sci(r.slide()), "each <= 0.01",
                        holds);
            }
        }
    }

    private void impact() {
        for (double ratio : new double[] {1e3, 1e4, 1e6}) {
            for (double e : new double[] {0, 1}) {
                MassRatio.ImpactResult r = MassRatio.impact(ratio, e);
                boolean holds = r.velocityError() <= 1e-12 && r.heavyRelativeError() <= 1e-9
                        && r.relativeMomentumError() <= 1e-12;
                row("impact", "light ball into heavy 1:" + sci(ratio) + ", e = " + (int) e,
                        "velocity error, heavy ball relative error, momentum error",
                        sci(r.velocityError()) + ", " + sci(r.heavyRelativeError()) + ", " + sci(r.relativeMomentumError()),
                        "<= 1e-12, 1e-9, 1e-12", holds);
            }
        }
    }

    private void speed() {
        for (double speed : new double[] {1e3, 1e4}) {
            for (FastBodies.Bullet bullet : FastBodies.Bullet.values()) {
                for (FastBodies.Wall wall : FastBodies.Wall.values()) {
                    speedRow(bullet, wall, speed, WorldConfig.DEFAULT_ITERATIONS);
                }
            }
        }
        for (FastBodies.Bullet bullet : FastBodies.Bullet.values()) {
            for (FastBodies.Wall wall : FastBodies.Wall.values()) {
                speedRow(bullet, wall, 1e4, 10);
            }
        }
    }

    private void speedRow(FastBodies.Bullet bullet, FastBodies.Wall wall, double speed, int iterations) {
        FastBodies.Result r = FastBodies.fire(bullet, wall, speed, iterations, scale.shots(), 7);
        row("speed", String.format(Locale.ROOT, "%s at %s units/s vs %s, %d iterations (travel %s sizes/iteration)",
                bullet.name().toLowerCase(Locale.ROOT), sci(speed), wall.name().toLowerCase(Locale.ROOT), iterations,
                sci(r.travelPerIterationOverSize())), "shots through the wall", r.tunnelled() + " of " + r.shots(), "0",
                r.tunnelled() == 0);
    }

    private void size() {
        for (Sizes.Row r : Sizes.run(250)) {
            row("size", r.body() + " of size " + sci(r.size()) + " (one scene, 5 s)", "overlap / size, tilt, |vy|",
                    sci(r.relativeOverlap()) + ", " + sci(r.tilt()) + ", " + sci(r.verticalSpeed()),
                    "overlap/size <= 0.03", r.relativeOverlap() <= 0.03);
        }
    }

    private void far() {
        for (double offset : new double[] {1e3, 1e6, 1e9}) {
            FarFromOrigin.Result r = FarFromOrigin.compare(offset, 250);
            StringBuilder figure = new StringBuilder();
            for (int i = 0; i < FarFromOrigin.BODIES.length; i++) {
                figure.append(i == 0 ? "" : ", ").append(FarFromOrigin.BODIES[i]).append(' ')
                        .append(sci(r.deviations()[i]));
            }
            figure.append(String.format(Locale.ROOT, " (worst %.0f ulp of the offset)", r.worst() / r.ulp()));
            row("far", "scene translated by " + sci(offset) + " (5 s)", "max deviation from the untranslated run",
                    figure.toString(), "<= 1e-6", r.worst() <= 1e-6);
        }
    }

    private void stiff() {
        double mass = 1e-3;
        for (double k : new double[] {1e3, 1e5, 1e6, 1e7}) {
            for (boolean truncated : new boolean[] {false, true}) {
                stiffRow(mass, k, WorldConfig.DEFAULT_SUBSTEPS, truncated);
            }
            int stable = StiffConnector.stableSubsteps(mass, k, WorldConfig.DEFAULT_DELTA_T,
                    WorldConfig.DEFAULT_ITERATIONS);
            int accurate = StiffConnector.accurateSubsteps(mass, k, WorldConfig.DEFAULT_DELTA_T,
                    WorldConfig.DEFAULT_ITERATIONS);
            if (stable > WorldConfig.DEFAULT_SUBSTEPS) {
                stiffRow(mass, k, stable, false);
            }
            if (accurate > WorldConfig.DEFAULT_SUBSTEPS) {
                stiffRow(mass, k, accurate, false);
            }
        }
    }

    private void stiffRow(double mass, double k, int substeps, boolean truncated) {
        StiffConnector.Result r = StiffConnector.run(mass, k, substeps, truncated, 50);
        String figure = r.failure() != null ? "blew up: " + r.failure()
                : String.format(Locale.ROOT, "%.4f", r.amplitudeRatio())
                        + (r.truncated() ? "" : String.format(Locale.ROOT, " (closed-form bound %.4f)", r.expectedRatio()));
        row("stiff", String.format(Locale.ROOT, "k = %s on m = %s, %d sub-steps (h·ω = %.2f), %s", sci(k), sci(mass),
                substeps, r.hOmega(), truncated ? "truncated ±10" : "untruncated"), "peak amplitude / initial (1 s)",
                figure, "finite and <= 1.2", !r.blewUp() && r.amplitudeRatio() <= 1.2
                        && (r.truncated() || r.amplitudeRatio() <= r.expectedRatio() * (1 + 1e-6)));
    }

    private void longRuns() {
        WorldConfig fast = LongRuns.fastConfig(Integrator.SEMI_IMPLICIT_EULER);
        restRow(fast, scale.longUpdates());
        restRow(WorldConfig.DEFAULT, Math.min(scale.longUpdates(), 10_000));
        for (Integrator integrator : Integrator.values()) {
            long start = System.nanoTime(); // determinism-exempt: benchmark timing, not simulation
            LongRuns.SpringResult r = LongRuns.spring(LongRuns.fastConfig(integrator), scale.longUpdates());
            double micros = (System.nanoTime() - start) / 1e3 / scale.longUpdates(); // determinism-exempt: benchmark timing
            row("long", String.format(Locale.ROOT, "undamped spring, %s, %s updates, %s (%.1f µs/update)",
                    integrator, sci(scale.longUpdates()), describe(r.config()), micros), "E/E0 range",
                    String.format(Locale.ROOT, "[%.6f, %.6f] (closed form [%.6f, %.6f])", r.minEnergyRatio(),
                            r.maxEnergyRatio(), r.expectedLow(), r.expectedHigh()),
                    String.format(Locale.ROOT, "within [%.6f, %.6f]", r.boundLow(), r.boundHigh()),
                    r.minEnergyRatio() >= r.boundLow() - 1e-9 && r.maxEnergyRatio() <= r.boundHigh() + 1e-9);
        }
    }

    private void restRow(WorldConfig config, long updates) {
        long start = System.nanoTime(); // determinism-exempt: benchmark timing, not simulation
        LongRuns.RestResult r = LongRuns.rest(config, updates);
        double micros = (System.nanoTime() - start) / 1e3 / updates; // determinism-exempt: benchmark timing
        row("long", String.format(Locale.ROOT, "resting box, %s updates, %s (%.1f µs/update)", sci(updates),
                describe(config), micros), "max creep, settle, tilt",
                sci(r.creep()) + ", " + sci(r.settle()) + ", " + sci(r.tilt()),
                "creep <= 1e-5, settle <= 1e-3, tilt <= 1e-5",
                r.creep() <= 1e-5 && r.settle() <= 1e-3 && r.tilt() <= 1e-5);
    }

    private void deltaT() {
        for (double dt : DeltaTRange.DELTA_TS) {
            DeltaTRange.Result r = DeltaTRange.run(dt, 1000);
            boolean fall = Math.abs(r.fallRelativeError() - r.fallExpectedRelativeError())
                    <= 0.01 * r.fallExpectedRelativeError();
            boolean box = r.boxSink() <= 0.0006 && r.boxVerticalSpeed() <= 1e-6;
            boolean spring = r.springEnergyDeviation() <= r.springBound() + 1e-9;
            row("deltat", "deltaT " + sci(dt) + ", 1000 updates, 100 iterations × 2 sub-steps",
                    "free-fall rel. error (expected h/t), box sink, |vy|, spring |E/E0 - 1|",
                    sci(r.fallRelativeError()) + " (" + sci(r.fallExpectedRelativeError()) + "), " + sci(r.boxSink())
                            + ", " + sci(r.boxVerticalSpeed()) + ", " + sci(r.springEnergyDeviation()),
                    "fall within 1% of h/t, sink <= 6e-4, |vy| <= 1e-6, spring <= " + sci(r.springBound()),
                    fall && box && spring);
        }
    }

    private void cases(String extreme, List<BadInput.Case> cases, String expected) {
        for (BadInput.Case c : cases) {
            row(extreme, c.attempt(), expected, c.refused() ? c.message() : "accepted", expected, c.refused());
        }
    }

    /** The row's setting; contact settings only when not the defaults, so default rows read as they always have. */
    static String describe(WorldConfig c) {
        String text = String.format(Locale.ROOT, "deltaT %s, %d iterations × %d sub-steps", sci(c.deltaT()),
                c.iterations(), c.substeps());
        ContactSettings contacts = c.contacts();
        return contacts.isDefault() ? text : text + String.format(Locale.ROOT, ", contacts %d velocity + %d position"
                + " passes, impulses %s", contacts.velocityPasses(), contacts.positionPasses(), contacts.timing());
    }

    /** Three significant digits in scientific notation, Locale.ROOT, so the text is the same everywhere. */
    static String sci(double v) {
        return String.format(Locale.ROOT, "%.3g", v);
    }

    /** The rows as a text table (one case per line, its figure and bound, then the verdict). */
    public static String format(Row r) {
        return String.format(Locale.ROOT, "%-10s %-5s %s | %s: %s | bound %s", r.extreme(), r.holds() ? "holds" : "BREAKS",
                r.setting(), r.measured(), r.figure(), r.bound());
    }

    /** The row as a Markdown table row: setting | measured | figure | bound | verdict. */
    public static String markdown(Row r) {
        return "| " + cell(r.extreme()) + " | " + cell(r.setting()) + " | " + cell(r.measured()) + " | "
                + cell(r.figure()) + " | " + cell(r.bound()) + " | " + (r.holds() ? "holds" : "**breaks**") + " |";
    }

    /** A table cell: a literal | (as in |vy|) would end the cell, so it is escaped. */
    private static String cell(String text) {
        return text.replace("|", "\\|");
    }

    /** Header of {@link #markdown}. */
    public static List<String> markdownHeader() {
        List<String> header = new ArrayList<>();
        header.add("| extreme | case | measured | figure | bound | verdict |");
        header.add("|---|---|---|---|---|---|");
        return header;
    }
}
