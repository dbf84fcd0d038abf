#include "solver/flow/PressureSolver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <Eigen/IterativeLinearSolvers>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace sailtank {

void ensureMpiInitialised() {
    static std::once_flag once;
    std::call_once(once, [] {
        int initialised = 0;
        MPI_Initialized(&initialised);
        if (!initialised) {
            int provided = 0;
            MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
            std::atexit([] {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised) MPI_Finalize();
            });
        }
    });
}

namespace {

// The preconditioner set-up of a Krylov solver that keeps an AMG hierarchy built on an earlier
// matrix (BoomerAMG's solve smooths on the matrix it is given, the coarse levels stay).
HYPRE_Int keepHierarchy(HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector) { return 0; }

}  // namespace

struct HyprePressureSolver::Impl {
    double tolerance;
    int maxIterations;
    int reuseLimit;  // matrices after the one a hierarchy was built on that may keep it
    HYPRE_IJMatrix A = nullptr;          // the Krylov solver's matrix
    HYPRE_IJMatrix amgMatrix = nullptr;  // the one the hierarchy was built on, if another
    HYPRE_ParCSRMatrix parA = nullptr;
    HYPRE_Solver amg = nullptr, krylov = nullptr;
    bool symmetric = true;
    bool krylovSetUp = false;  // on the first solve after setMatrix
    bool freshHierarchy = true;  // the Krylov set-up builds the hierarchy on A
    int n = 0;
    int matricesKept = 0;         // matrices since the hierarchy was built
    int setupIterations = -1;     // iterations of the first solve on a new hierarchy
    bool rebuildNext = false;     // a kept hierarchy has become too weak, or renewPreconditioner()
    int hierarchies = 0;          // built so far

    void destroyKrylov() {
        if (krylov) (symmetric ? HYPRE_ParCSRPCGDestroy : HYPRE_ParCSRGMRESDestroy)(krylov);
        krylov = nullptr;
    }
    void destroyHierarchy() {
        if (amg) HYPRE_BoomerAMGDestroy(amg);
        if (amgMatrix) HYPRE_IJMatrixDestroy(amgMatrix);
        amg = nullptr;
        amgMatrix = nullptr;
    }
    void release() {
        destroyKrylov();
        destroyHierarchy();
        if (A) HYPRE_IJMatrixDestroy(A);
        A = nullptr;
    }

    void createHierarchy() {
        HYPRE_BoomerAMGCreate(&amg);
        ++hierarchies;
        HYPRE_BoomerAMGSetCoarsenType(amg, 10);  // HMIS
        HYPRE_BoomerAMGSetInterpType(amg, 6);    // extended+i
        HYPRE_BoomerAMGSetPMaxElmts(amg, 4);
        if (symmetric) {
            HYPRE_BoomerAMGSetRelaxType(amg, 8);  // l1 symmetric Gauss-Seidel
        } else {
            // Forward Gauss-Seidel down the V-cycle, backward up (symmetric as a whole): half
            // the smoothing work of symmetric sweeps both ways, for 2 more iterations (11 instead
            // of 9 at 46,656 cells, 14 instead of 12 at 357,911) and 7-12 % less time a step.
            HYPRE_BoomerAMGSetRelaxType(amg, 6);
            HYPRE_BoomerAMGSetCycleRelaxType(amg, 3, 1);
            HYPRE_BoomerAMGSetCycleRelaxType(amg, 4, 2);
        }
        HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
        HYPRE_BoomerAMGSetAggNumLevels(amg, 1);
        HYPRE_BoomerAMGSetMaxIter(amg, 1);
        HYPRE_BoomerAMGSetTol(amg, 0.0);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        freshHierarchy = true;
        matricesKept = 0;
        setupIterations = -1;
        rebuildNext = false;
    }

    // The Krylov solver of the current matrix with the current hierarchy as preconditioner. One
    // solver object serves every matrix of the same size: its set-up allocates its work vectors
    // (51 of them for GMRES) only once.
    void prepareKrylov() {
        const auto setup = freshHierarchy ? reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup)
                                          : reinterpret_cast<HYPRE_PtrToSolverFcn>(keepHierarchy);
        const auto apply = reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve);
        if (symmetric) {
            if (!krylov) {
                HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &krylov);
                HYPRE_PCGSetTol(krylov, tolerance);
                HYPRE_PCGSetMaxIter(krylov, maxIterations);
                HYPRE_PCGSetTwoNorm(krylov, 1);
            }
            HYPRE_PCGSetPrecond(krylov, apply, setup, amg);
        } else {
            if (!krylov) {
                HYPRE_ParCSRGMRESCreate(MPI_COMM_SELF, &krylov);
                HYPRE_GMRESSetTol(krylov, tolerance);
                HYPRE_GMRESSetMaxIter(krylov, maxIterations);
                HYPRE_GMRESSetKDim(krylov, 50);
            }
            HYPRE_GMRESSetPrecond(krylov, apply, setup, amg);
        }
        krylovSetUp = false;
    }

    // A new hierarchy on the current matrix.
    void rebuild() {
        destroyHierarchy();
        createHierarchy();
        prepareKrylov();
    }

    PressureSolveReport run(HYPRE_ParVector b, HYPRE_ParVector x) {
        HYPRE_Int its = 0;
        HYPRE_Real res = 0.0;
        if (symmetric) {
            if (!krylovSetUp) HYPRE_ParCSRPCGSetup(krylov, parA, b, x);
            HYPRE_ParCSRPCGSolve(krylov, parA, b, x);
            HYPRE_PCGGetNumIterations(krylov, &its);
            HYPRE_PCGGetFinalRelativeResidualNorm(krylov, &res);
        } else {
            if (!krylovSetUp) HYPRE_ParCSRGMRESSetup(krylov, parA, b, x);
            HYPRE_ParCSRGMRESSolve(krylov, parA, b, x);
            HYPRE_GMRESGetNumIterations(krylov, &its);
            HYPRE_GMRESGetFinalRelativeResidualNorm(krylov, &res);
        }
        krylovSetUp = true;
        freshHierarchy = false;
        HYPRE_ClearAllErrors();
        PressureSolveReport report;
        report.iterations = its;
        report.relativeResidual = res;
        report.converged = res <= tolerance * 1.0001;
        return report;
    }
};

HyprePressureSolver::HyprePressureSolver(double tolerance, int maxIterations, int preconditionerReuse)
    : impl_(std::make_unique<Impl>()) {
    ensureMpiInitialised();
    impl_->tolerance = tolerance;
    impl_->maxIterations = maxIterations;
    impl_->reuseLimit = preconditionerReuse;
}

HyprePressureSolver::~HyprePressureSolver() { impl_->release(); }

int HyprePressureSolver::hierarchiesBuilt() const { return impl_->hierarchies; }

void HyprePressureSolver::renewPreconditioner() { impl_->rebuildNext = true; }

void HyprePressureSolver::setMatrix(const SparseRowMatrix& M, bool symmetric) {
    Impl& s = *impl_;
    const bool sameShape = s.n == int(M.rows()) && s.symmetric == symmetric;
    const bool keep = s.amg && s.reuseLimit > 0 && !s.rebuildNext && s.matricesKept < s.reuseLimit && sameShape;
    if (!sameShape) s.destroyKrylov();
    if (keep) {
        if (!s.amgMatrix) s.amgMatrix = s.A;  // the hierarchy's own matrix stays alive with it
        else HYPRE_IJMatrixDestroy(s.A);
        ++s.matricesKept;
    } else {
        s.destroyHierarchy();
        if (s.A) HYPRE_IJMatrixDestroy(s.A);
    }
    s.A = nullptr;
    s.symmetric = symmetric;
    s.n = int(M.rows());
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, s.n - 1, 0, s.n - 1, &s.A);
    HYPRE_IJMatrixSetObjectType(s.A, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(std::size_t(s.n)), rows(std::size_t(s.n));
    for (int r = 0; r < s.n; ++r) {
        sizes[std::size_t(r)] = M.outerIndexPtr()[r + 1] - M.outerIndexPtr()[r];
        rows[std::size_t(r)] = r;
    }
    HYPRE_IJMatrixSetRowSizes(s.A, sizes.data());
    HYPRE_IJMatrixInitialize(s.A);
    std::vector<HYPRE_Int> cols(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
    std::vector<HYPRE_Real> vals(M.valuePtr(), M.valuePtr() + M.nonZeros());
    HYPRE_IJMatrixSetValues(s.A, s.n, sizes.data(), rows.data(), cols.data(), vals.data());
    HYPRE_IJMatrixAssemble(s.A);
    HYPRE_IJMatrixGetObject(s.A, reinterpret_cast<void**>(&s.parA));
    if (!keep) s.createHierarchy();
    s.prepareKrylov();
}

PressureSolveReport HyprePressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    Impl& s = *impl_;
    if (!s.A) throw std::logic_error("HyprePressureSolver: solve before setMatrix");
    HYPRE_IJVector hb, hx;
    HYPRE_ParVector pb, px;
    std::vector<HYPRE_Int> idx(std::size_t(s.n));
    for (int r = 0; r < s.n; ++r) idx[std::size_t(r)] = r;
    for (auto [v, data] : {std::pair<HYPRE_IJVector*, const double*>{&hb, b.data()}, std::pair<HYPRE_IJVector*, const double*>{&hx, x.data()}}) {
        HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, s.n - 1, v);
        HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR);
        HYPRE_IJVectorInitialize(*v);
        HYPRE_IJVectorSetValues(*v, s.n, idx.data(), const_cast<double*>(data));
        HYPRE_IJVectorAssemble(*v);
    }
    HYPRE_IJVectorGetObject(hb, reinterpret_cast<void**>(&pb));
    HYPRE_IJVectorGetObject(hx, reinterpret_cast<void**>(&px));
    static_assert(sizeof(HYPRE_Int) == sizeof(int));
    PressureSolveReport report = s.run(pb, px);
    if (!report.converged && s.matricesKept > 0) {
        // The kept hierarchy no longer serves this matrix: a new one, going on from x.
        const int spent = report.iterations;
        s.rebuild();
        report = s.run(pb, px);
        report.iterations += spent;
    } else if (s.setupIterations < 0) {
        s.setupIterations = report.iterations;
    } else if (s.matricesKept > 0 && report.iterations > s.setupIterations + s.setupIterations / 2 + 1) {
        s.rebuildNext = true;  // 50 % more iterations than on its own matrix: cheaper to rebuild
    }
    report.converged = report.converged || b.norm() == 0.0;
    HYPRE_IJVectorGetValues(hx, s.n, idx.data(), x.data());
    HYPRE_IJVectorDestroy(hb);
    HYPRE_IJVectorDestroy(hx);
    return report;
}

struct EigenPressureSolver::Impl {
    double tolerance;
    int maxIterations;
    Preconditioner preconditioner;
    bool symmetric = true;
    const SparseRowMatrix* A = nullptr;
    Eigen::ConjugateGradient<SparseRowMatrix, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
    Eigen::BiCGSTAB<SparseRowMatrix, Eigen::DiagonalPreconditioner<double>> bicgDiagonal;
    Eigen::BiCGSTAB<SparseRowMatrix, Eigen::IncompleteLUT<double>> bicgIlu;
};

EigenPressureSolver::EigenPressureSolver(double tolerance, int maxIterations, Preconditioner p)
    : impl_(std::make_unique<Impl>()) {
    impl_->tolerance = tolerance;
    impl_->maxIterations = maxIterations;
    impl_->preconditioner = p;
}

EigenPressureSolver::~EigenPressureSolver() = default;

const char* EigenPressureSolver::name() const {
    if (impl_->preconditioner == Preconditioner::IncompleteLUT) return "Eigen BiCGSTAB + IncompleteLUT";
    return impl_->symmetric ? "Eigen CG + diagonal" : "Eigen BiCGSTAB + diagonal";
}

void EigenPressureSolver::setMatrix(const SparseRowMatrix& A, bool symmetric) {
    Impl& s = *impl_;
    s.A = &A;
    s.symmetric = symmetric;
    if (s.preconditioner == Preconditioner::IncompleteLUT) {
        s.bicgIlu.setTolerance(s.tolerance);
        s.bicgIlu.setMaxIterations(s.maxIterations);
        s.bicgIlu.compute(A);
    } else if (symmetric) {
        s.cg.setTolerance(s.tolerance);
        s.cg.setMaxIterations(s.maxIterations);
        s.cg.compute(A);
    } else {
        s.bicgDiagonal.setTolerance(s.tolerance);
        s.bicgDiagonal.setMaxIterations(s.maxIterations);
        s.bicgDiagonal.compute(A);
    }
}

PressureSolveReport EigenPressureSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    Impl& s = *impl_;
    if (!s.A) throw std::logic_error("EigenPressureSolver: solve before setMatrix");
    PressureSolveReport r;
    auto run = [&](auto& solver) {
        x = solver.solveWithGuess(b, x);
        r.iterations = int(solver.iterations());
        r.relativeResidual = solver.error();
        r.converged = solver.info() == Eigen::Success;
    };
    if (s.preconditioner == Preconditioner::IncompleteLUT) run(s.bicgIlu);
    else if (s.symmetric) run(s.cg);
    else run(s.bicgDiagonal);
    return r;
}

std::unique_ptr<PressureSolver> makePressureSolver(const SchemeOptions& o) {
    if (o.pressureSolver == PressureSolverKind::EigenBiCGSTAB)
        return std::make_unique<EigenPressureSolver>(o.pressureTolerance, o.pressureMaxIterations,
                                                     EigenPressureSolver::Preconditioner::IncompleteLUT);
    return std::make_unique<HyprePressureSolver>(o.pressureTolerance, o.pressureMaxIterations,
                                                 o.pressurePreconditionerReuse);
}

}  // namespace sailtank
