package crappy.architecture;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;

/**
 * What the engine's main code may use: the JDK's core only (no windowing, no JSON, no benchmark
 * or game code), collision internals seen by the dynamics that drive them and nobody else,
 * packages without cycles, and no system property or environment variable (behaviour comes from
 * configuration only). A violation fails the build with the offending class and member.
 */
@AnalyzeClasses(packages = "crappy", importOptions = ImportOption.DoNotIncludeTests.class)
class EngineBoundariesTest {
    @ArchTest
    static final ArchRule noToolkitJsonOrOutsideCode = noClasses().that().resideInAPackage("crappy..")
            .should().dependOnClassesThat().resideInAnyPackage(
                    "java.awt..", "javax.swing..", "javax.imageio..", "javax.sound..",
                    "com.fasterxml..", "spacetow..", "crappy.bench..")
            .because("the engine is a library: drawing toolkits, file formats and measurement live in other modules");

    @ArchTest
    static final ArchRule collisionIsInternal = noClasses()
            .that().resideOutsideOfPackages("crappy.collision..", "crappy.dynamics..")
            .should().dependOnClassesThat().resideInAPackage("crappy.collision..")
            .because("narrow- and broad-phase internals are driven by the dynamics' step, not by callers");

    @ArchTest
    static final ArchRule packagesFreeOfCycles = slices().matching("crappy.(*)..").should().beFreeOfCycles();

    @ArchTest
    static final ArchRule noPropertiesOrEnvironment = EngineRules.NO_PROPERTIES_OR_ENVIRONMENT;
}
