package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.logging.Level;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.openqa.selenium.By;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.logging.LogEntry;
import org.openqa.selenium.logging.LogType;
import org.openqa.selenium.logging.LoggingPreferences;
import spacetow.golden.Ci;
import spacetow.golden.GoldenFixtures;
import spacetow.trace.DivergentTraces;

/**
 * The {@code --html} reports opened in a real headless browser: Debian's Chromium driven through
 * its own chromedriver (Selenium), never a downloaded browser. Checks that every section renders,
 * the error plot is drawn, the timeline toggle works and the console has no errors. CI installs
 * the browser (.ci/run) and fails without it; elsewhere the test is skipped when it is missing.
 */
class HtmlReportBrowserTest {
    static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    static final Path CHROMEDRIVER = Path.of("/usr/bin/chromedriver");
    static final List<String> SECTIONS = List.of("Outcome", "Event timeline", "First divergence", "Bodies",
            "Error growth", "Metadata");

    @TempDir
    static Path dir;
    static ChromeDriver browser;

    @BeforeAll
    static void open() {
        boolean present = Files.isExecutable(CHROMIUM) && Files.isExecutable(CHROMEDRIVER);
        if (!present && Ci.on(System.getenv())) {
            throw new AssertionError("CI must install Debian's chromium and chromium-driver (.ci/run)");
        }
        assumeTrue(present, "no /usr/bin/chromium and /usr/bin/chromedriver here (apt-get install chromium chromium-driver)");
        ChromeOptions options = new ChromeOptions().setBinary(CHROMIUM.toFile()).addArguments("--headless=new",
                "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage");
        LoggingPreferences logs = new LoggingPreferences();
        logs.enable(LogType.BROWSER, Level.ALL);
        options.setCapability("goog:loggingPrefs", logs);
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(CHROMEDRIVER.toFile())
                .build();
        browser = new ChromeDriver(service, options);
    }

    @AfterAll
    static void close() {
        if (browser != null) {
            browser.quit();
        }
    }

    private static void load(Path index) {
        assertTrue(Files.isRegularFile(index), index + " was written");
        browser.get(index.toUri().toString());
    }

    private static void noConsoleErrors() {
        List<LogEntry> errors = browser.manage().logs().get(LogType.BROWSER).getAll().stream()
                .filter(e -> e.getLevel().intValue() >= Level.WARNING.intValue()).toList();
        assertEquals(List.of(), errors, "console errors");
    }

    private static void sectionsRender(WebElement section) {
        List<String> headings = section.findElements(By.tagName("h3")).stream().map(WebElement::getText).toList();
        assertEquals(SECTIONS, headings);
        assertTrue(section.findElement(By.cssSelector("table.outcomes")).isDisplayed());
        assertTrue(section.findElement(By.cssSelector("table.first")).getText().contains("ulp"));
        assertTrue(section.findElement(By.cssSelector("svg.error-plot")).isDisplayed());
        assertFalse(section.findElements(By.cssSelector("svg.error-plot polyline")).isEmpty(), "an error curve is drawn");
    }

    @Test
    void theDiffReportRendersEverySectionWithNoConsoleErrors() throws IOException {
        Path a = dir.resolve("a.mcap");
        Path b = dir.resolve("b.mcap");
        String scene = GoldenFixtures.repo().root().resolve("fixtures/scenes/pendulum.json").toString();
        assertEquals(ExitCode.OK, run("sim", scene, "--updates", "60", "--out", a.toString()).code());
        DivergentTraces.pendulum(b, 60);
        Path out = dir.resolve("diff-report");
        CliRun r = run("diff", a.toString(), b.toString(), "--html", out.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.err());
        assertTrue(r.out().contains("html: " + out.resolve("index.html")), r.out());
        load(out.resolve("index.html"));
        assertTrue(browser.getTitle().startsWith("diff a.mcap b.mcap"), browser.getTitle());
        sectionsRender(browser.findElement(By.cssSelector("section.diff")));
        noConsoleErrors();
    }

    @Test
    void theGoldenReportLinksEachFailureToItsStory() throws IOException {
        Path repo = dir.resolve("repo");
        GoldenFixtures.copy(repo, "level2-crash", "level3-crash");
        Path script = repo.resolve("fixtures/inputs/level2-crash.txt");
        Files.writeString(script, Files.readString(script).replaceFirst("(?m)^1 up", "1 none\n1 up"));
        Path out = dir.resolve("golden-report");
        GoldenCli r = GoldenCli.run(Map.of(), "golden", "verify", "--root", repo.toString(), "--ci", "--html", out.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.err());
        assertTrue(r.out().contains("html: " + out.resolve("index.html")), r.out());
        load(out.resolve("index.html"));
        List<WebElement> rows = browser.findElements(By.cssSelector("table.goldens tr"));
        assertEquals(3, rows.size(), "a header and one row per golden");
        assertTrue(rows.get(2).getText().contains("OK"));
        browser.findElement(By.linkText("level2/level2-crash")).click();
        WebElement section = browser.findElement(By.id("golden-level2-crash"));
        sectionsRender(section);
        assertTrue(section.findElement(By.cssSelector("p.verdict")).getText().contains("first divergence"));
        WebElement shifted = section.findElement(By.cssSelector("table.timeline tr.shifted"));
        assertTrue(shifted.getText().contains("+1"), "one update of input more: every event one update later");
        browser.findElement(By.id("toggle-identical")).click();
        assertTrue(browser.findElement(By.tagName("body")).getAttribute("class").contains("hide-identical"));
        assertTrue(shifted.isDisplayed(), "the checkbox hides only the events both runs share");
        noConsoleErrors();
    }
}
